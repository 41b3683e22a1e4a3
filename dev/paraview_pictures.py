"""The pictures of docs/paraview.md, from a real run, drawn by VTK's own
pipeline as ParaView draws it (ParaView is VTK: the same reader of the .vtp
files, the same Glyph of spheres scaled by `diameter`, the same colouring).

    xvfb-run -a /usr/bin/python3 dev/paraview_pictures.py RUN_DIR OUT_DIR

RUN_DIR: a 3D chute run with snapshots (docs/paraview.md names the one it
shows); writes OUT_DIR/paraview_flow.png (the last snapshot: spheres by
diameter, coloured by the stream-wise velocity, the base grey) and
OUT_DIR/paraview_voids.png (base_voids.vtp coloured by R_aij over the base
particles). Debian 12's VTK 9.1 renders through X11 only: run it under
Xvfb (package xvfb)."""
import os
import re
import sys

import vtk

run, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)


KEEP = []  # the pipeline's objects, alive until the pictures are drawn


def read(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    KEEP.append(r)
    return r.GetOutput()


def spheres(polydata, resolution=16):
    """Glyphs of spheres of the particles' `diameter` (ParaView: Glyph, Sphere, Scale Array diameter, factor 1)."""
    polydata.GetPointData().SetActiveScalars("diameter")
    s = vtk.vtkSphereSource()
    s.SetRadius(0.5)
    s.SetThetaResolution(resolution)
    s.SetPhiResolution(resolution)
    g = vtk.vtkGlyph3D()
    g.SetInputData(polydata)
    g.SetSourceConnection(s.GetOutputPort())
    g.SetScaleModeToScaleByScalar()
    g.SetScaleFactor(1.0)
    g.SetColorModeToColorByScalar()
    g.Update()
    KEEP.extend([s, g])
    return g


def grey_spheres(polydata, grey, opacity=1.0):
    """The base's particles as grey spheres (no colour map)."""
    m = vtk.vtkPolyDataMapper()
    m.SetInputConnection(spheres(polydata).GetOutputPort())
    m.ScalarVisibilityOff()
    a = vtk.vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(grey, grey, grey)
    a.GetProperty().SetOpacity(opacity)
    KEEP.extend([m, a])
    return a


def text(renderer, words, y):
    """A line of black text at height y (pixels) of the picture."""
    t = vtk.vtkTextActor()
    t.SetInput(words)
    t.GetTextProperty().SetColor(0, 0, 0)
    t.GetTextProperty().SetFontSize(16)
    t.SetPosition(10, y)
    renderer.AddActor2D(t)


def lut(lo, hi, title):
    t = vtk.vtkLookupTable()
    t.SetRange(lo, hi)
    t.SetHueRange(0.667, 0.0)  # blue to red, as ParaView's rainbow
    t.Build()
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(t)
    bar.SetTitle(title)
    bar.SetNumberOfLabels(5)
    bar.SetWidth(0.08)
    bar.SetHeight(0.5)
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)
    return t, bar


def save(renderer, path, size=(1000, 560)):
    w = vtk.vtkRenderWindow()
    w.SetOffScreenRendering(1)
    w.AddRenderer(renderer)
    w.SetSize(*size)
    w.Render()
    f = vtk.vtkWindowToImageFilter()
    f.SetInput(w)
    f.Update()
    png = vtk.vtkPNGWriter()
    png.SetFileName(path + ".tmp.png")
    png.SetInputConnection(f.GetOutputPort())
    png.Write()
    os.replace(path + ".tmp.png", path)


pvd = open(os.path.join(run, "chute.pvd")).read()
last = re.findall(r'file="([^"]+)"', pvd)[-1]
flow = read(os.path.join(run, last))
base = read(os.path.join(run, "base.vtp"))
t_after = flow.GetFieldData().GetArray("time_after_tilt").GetValue(0)

# The flow: the moving particles (fixed = 0) coloured by v_x, the base grey.
ren = vtk.vtkRenderer()
ren.SetBackground(1, 1, 1)
pts = vtk.vtkPolyData()
points, diameter, vx = vtk.vtkPoints(), vtk.vtkDoubleArray(), vtk.vtkDoubleArray()
diameter.SetName("diameter")
vx.SetName("velocity_x")
fixed = flow.GetPointData().GetArray("fixed")
vel = flow.GetPointData().GetArray("velocity")
dia = flow.GetPointData().GetArray("diameter")
for k in range(flow.GetNumberOfPoints()):
    if fixed.GetTuple1(k) != 0:
        continue
    points.InsertNextPoint(flow.GetPoint(k))
    diameter.InsertNextValue(dia.GetTuple1(k))
    vx.InsertNextValue(vel.GetTuple3(k)[0])
pts.SetPoints(points)
pts.GetPointData().AddArray(diameter)
pts.GetPointData().AddArray(vx)
gv = spheres(pts)
lo, hi = vx.GetRange()
table, bar = lut(lo, hi, "v_x, m/s")
m = vtk.vtkPolyDataMapper()
m.SetInputConnection(gv.GetOutputPort())
m.SetLookupTable(table)
m.SetScalarRange(lo, hi)
m.SetScalarModeToUsePointFieldData()
m.SelectColorArray("velocity_x")
a = vtk.vtkActor()
a.SetMapper(m)
ren.AddActor(a)
ren.AddActor(grey_spheres(base, 0.6))
ren.AddActor2D(bar)
time_value = flow.GetFieldData().GetArray("TimeValue").GetValue(0)
text(ren, "%s: %.2f s after the tilt (TimeValue %.3f s)" % (last, t_after, time_value), 530)
cam = ren.GetActiveCamera()
cam.SetViewUp(0, 1, 0)
cam.SetPosition(-0.6, 0.35, 0.9)
ren.ResetCamera()
cam.Zoom(1.3)
save(ren, os.path.join(out, "paraview_flow.png"))

# The voids of the base's top layer coloured by R_aij, over its particles.
all_voids = read(os.path.join(run, "base_voids.vtp"))
# The top layer's voids (ParaView: Threshold on `layer` at its largest value).
top = all_voids.GetCellData().GetArray("layer").GetRange()[1]
threshold = vtk.vtkThreshold()
threshold.SetInputData(all_voids)
threshold.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_CELLS, "layer")
threshold.SetLowerThreshold(top - 0.5)
threshold.SetUpperThreshold(top + 0.5)
surface = vtk.vtkGeometryFilter()
surface.SetInputConnection(threshold.GetOutputPort())
surface.Update()
KEEP.extend([threshold, surface])
voids = surface.GetOutput()
voids.GetCellData().SetActiveScalars("Ra")
ren = vtk.vtkRenderer()
ren.SetBackground(1, 1, 1)
table, bar = lut(0.0, 1.0, "R_aij")
vm = vtk.vtkPolyDataMapper()
vm.SetInputData(voids)
vm.SetLookupTable(table)
vm.SetScalarRange(0.0, 1.0)
vm.SetScalarModeToUseCellData()
va = vtk.vtkActor()
va.SetMapper(vm)
ren.AddActor(va)
ren.AddActor(grey_spheres(base, 0.75, 0.35))
ren.AddActor2D(bar)
text(ren, "base_voids.vtp, top layer (layer %d): R_aij of each void; base.vtp's particles" % top, 530)
cam = ren.GetActiveCamera()
cam.SetFocalPoint(0, 0, 0)
cam.SetPosition(0, 1, 0)  # from above: x to the right, z down the picture
cam.SetViewUp(0, 0, -1)
ren.ResetCamera()
cam.Zoom(1.3)
save(ren, os.path.join(out, "paraview_voids.png"), (1000, 560))
print("written: %s, %s" % (os.path.join(out, "paraview_flow.png"), os.path.join(out, "paraview_voids.png")))
