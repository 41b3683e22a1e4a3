#!/usr/bin/env python3
"""A poured base, its roughness R_a, and a picture of where it is rough.

Pours a base of Table I (Sets 1-6: spheres of d = 5 mm poured onto a wall
and trimmed to H_b = 1.8 d), computes R_a for flow spheres of the same size
(Phi = 1), and draws the top view of its top layer: every void (a Delaunay
triangle of the layer's centres) coloured by its local roughness R_aij
(Eq. 7), the particles as circles. Red voids are those a flow particle
sinks deepest into; the report names R_a, R_p and the slip class.

usage: PYTHONPATH=build/python python3 examples/poured_base_roughness.py [OUT.png] [--box-dp 20 10]
"""
import argparse
import warnings

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PatchCollection, PolyCollection
from matplotlib.patches import Circle

import base_roughness as br

warnings.simplefilter("once", br.RoughnessWarning)  # the pour's report and R_a warn alike

p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("out", nargs="?", default="poured_base_roughness.png")
p.add_argument("--box-dp", type=float, nargs=2, default=(20.0, 10.0), metavar=("L", "W"),
               help="box length and width in flow-particle diameters (5 mm)")
p.add_argument("--seed", type=int, default=1)
a = p.parse_args()

dp = 0.005
base = br.generate_base("poured", phi=1.0, hb=1.8, seed=a.seed, box_x=a.box_dp[0] * dp, box_z=a.box_dp[1] * dp)
r = base.roughness(phi=1.0)
print(f"poured base: {base.centres.shape[0]} spheres, R_a = {r.Ra:.3f}, R_p = {r.Rp:.3f}, {r.cls}")
for layer in r.layers:
    print(f"  layer {layer['index']} ({layer['kind']}): R_aj = {layer['Ra_mean']:.3f}, w_j = {layer['w']:.3f}")

# The top layer's voids, each triangle unwrapped around its first vertex
# (the box is periodic in x and z).
L, W = base.box
top = max(l["index"] for l in r.layers)
here = r.layer_ij == top
xz = base.centres[:, [0, 2]]
tri = xz[r.void_particles[here]]
rel = tri - tri[:, :1, :]
rel[..., 0] -= L * np.round(rel[..., 0] / L)
rel[..., 1] -= W * np.round(rel[..., 1] / W)
tri = (tri[:, :1, :] + rel) / dp
# Each void and particle with its periodic images, so that the box's edges are covered.
shifts = [np.array([i * L, k * W]) / dp for i in (-1, 0, 1) for k in (-1, 0, 1)]
colour = np.tile(r.Ra_ij[here], len(shifts))
tri = np.concatenate([tri + s for s in shifts])

fig, ax = plt.subplots(figsize=(10, 10 * W / L * 1.25 + 1))
voids = PolyCollection(tri, array=colour, cmap="RdYlBu_r", edgecolors="none")
voids.set_clim(0.0, 1.0)
ax.add_collection(voids)
in_top = r.particle_layer == top - 2
d = base.diameters[in_top] / dp
ax.add_collection(PatchCollection([Circle(c + s, rad) for s in shifts for c, rad in zip(xz[in_top] / dp, d / 2)],
                                  facecolor="none", edgecolor="0.25", linewidth=0.6))
ax.set_xlim(0, L / dp)
ax.set_ylim(0, W / dp)
ax.set_aspect("equal")
ax.set_xlabel("x / d_p (stream-wise)")
ax.set_ylabel("z / d_p (span-wise)")
ax.set_title(f"Poured base (Phi = 1, H_b = 1.8 d): top layer, R_a = {r.Ra:.3f} ({r.cls})")
fig.colorbar(voids, ax=ax, orientation="horizontal", fraction=0.08, pad=0.12, label="local roughness R_aij (Eq. 7)")
fig.savefig(a.out, dpi=110, bbox_inches="tight")
print(f"wrote {a.out}")
