#!/usr/bin/env python3
"""R_a from Python against the same work in C++, side by side on one base.

A random 3D monolayer of N spheres (d = 5 mm, packing density 0.3, centres
at y = d/2, fixed seed) is written once as this project's CSV (17 digits,
read back exactly). Then, alternating, REPS times each:
  - C++: bench_roughness's BM_BaseFileRoughness3D on that file (the base
    checks and R_a with every void kept, the file read outside the timing);
  - Python: base_roughness.roughness() on the arrays (checks, conversion
    into the library's base, R_a, the per-void arrays handed to numpy).
Prints the medians and their ratio (target: Python within 10 % of C++).

usage: PYTHONPATH=build/python python3 bench/bench_python.py [--n 1000000]
       [--reps 5] [--bench-roughness build/bench/bench_roughness]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np

import base_roughness as br

warnings.simplefilter("ignore", br.RoughnessWarning)  # the trapping voids of a random layer


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--n", type=int, default=1_000_000)
    p.add_argument("--reps", type=int, default=5)
    p.add_argument("--bench-roughness", default=os.path.join(os.path.dirname(__file__), "..", "build", "bench",
                                                              "bench_roughness"))
    a = p.parse_args()
    d, eta = 0.005, 0.3
    side = float(np.sqrt(a.n * np.pi * d * d / (6 * eta)))
    rng = np.random.default_rng(20261217)
    centres = np.column_stack([rng.uniform(0, side, a.n), np.full(a.n, d / 2), rng.uniform(0, side, a.n)])
    diameters = np.full(a.n, d)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "monolayer.csv")
        br.write_base(path, centres, diameters, (side, side), vertical="y")
        base = br.read_base(path)  # the exact values the C++ side reads
        cpp, py = [], []
        for _ in range(a.reps):
            out = subprocess.run([a.bench_roughness, "--benchmark_filter=BM_BaseFileRoughness3D",
                                  "--benchmark_format=json"], env={**os.environ, "DEM_BENCH_BASE": path},
                                 check=True, capture_output=True, text=True)
            cpp.append(json.loads(out.stdout)["benchmarks"][0]["real_time"] / 1000.0)
            t0 = time.perf_counter()
            r = br.roughness(base.centres, base.diameters, base.box, 1.0, vertical="y")
            py.append(time.perf_counter() - t0)
    c, q = statistics.median(cpp), statistics.median(py)
    print(json.dumps({"n": a.n, "reps": a.reps, "Ra": r.Ra, "cpp_s": c, "python_s": q, "python_over_cpp": q / c,
                      "cpp_all_s": cpp, "python_all_s": py}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
