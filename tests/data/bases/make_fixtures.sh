#!/usr/bin/env bash
# Makes the base fixtures of tests/core/io/base_formats_test.cpp with the
# real programs: LAMMPS (lmp, Debian's lammps) pours and writes the 3D bases
# and the 2D line in every orientation; LIGGGHTS (Debian's liggghts) writes
# one of them as its dump and custom/vtk file; gzip compresses a dump. The
# reference CSVs (this project's format, y up) and the files of the programs
# that are not at hand (Yade's export.text, a MercuryDPM .data file, to
# their documented layouts) are written from the z-up LAMMPS dump by the
# small converter below, independent of the project's readers.
#   bash make_fixtures.sh        (in tests/data/bases; about 5 s)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
for kind in dense poured; do lmp -var kind "$kind" -in in.lammps.base -log none > /dev/null; done
lmp -in in.lammps.line2d -log none > /dev/null
liggghts -in in.liggghts.base -log none > /dev/null
rm -f liggghts_poured_z_boundingBox.vtk
gzip -n -c poured_z.dump > poured_z.dump.gz
python3 - <<'PY'
# z-up LAMMPS dump -> this project's CSV (x, y <- z, z <- y, d = 2 r), Yade
# export.text (#format x_y_z_r) and MercuryDPM .data (N time xmin ymin zmin
# xmax ymax zmax; x y z vx vy vz r and zeros for the angles, spins, species).
def dump(path):
    lines = open(path).read().split("\n")
    n = int(lines[3]); box = [tuple(map(float, lines[5 + a].split()[:2])) for a in range(3)]
    cols = lines[8].split()[2:]
    atoms = [dict(zip(cols, l.split())) for l in lines[9:9 + n]]
    return box, atoms
for kind in ("dense", "poured"):
    box, atoms = dump(f"{kind}_z.dump")
    with open(f"{kind}_reference.csv", "w") as f:
        f.write(f"# {kind} base from {kind}_z.dump, y up\n# box {box[0][1]-box[0][0]!r} {box[1][1]-box[1][0]!r}\nx,y,z,d\n")
        for a in atoms:
            f.write(f"{float(a['x'])-box[0][0]!r},{float(a['z'])!r},{float(a['y'])-box[1][0]!r},{2*float(a['radius'])!r}\n")
box, atoms = dump("poured_z.dump")
with open("yade_poured.txt", "w") as f:
    f.write("#format x_y_z_r\n")
    for a in atoms: f.write(f"{a['x']} {a['y']} {a['z']} {a['radius']}\n")
with open("mercury_poured.data", "w") as f:
    f.write(f"{len(atoms)} 0 {box[0][0]!r} {box[1][0]!r} {box[2][0]!r} {box[0][1]!r} {box[1][1]!r} {box[2][1]!r}\n")
    for a in atoms: f.write(f"{a['x']} {a['y']} {a['z']} 0 0 0 {a['radius']} 0 0 0 0 0 0 0\n")
PY
echo "fixtures written in $(pwd)"
