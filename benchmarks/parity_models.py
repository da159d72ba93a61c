#!/usr/bin/env python3
"""The parity pass on real models: curves flipped and the added deviation from the size
field's target segment counts (the same measure for every method) for quadflow's minimum-cost
solve (Mesh.QuadflowParity 1), the seed's elimination with greedy improvement and weights 1/n
(2), and making every curve even (3). One gmsh process per model and method.

  python3 benchmarks/parity_models.py [--build build] [MODEL ...]
"""
import argparse
import glob
import os
import re
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
METHODS = [(1, "minimum cost"), (2, "seed + greedy"), (3, "every curve even")]
LINE = re.compile(r"(\d+) of (\d+) surfaces odd, (\d+) curves flipped \(cost ([0-9.e+-]+)"
                  r"[^)]*\), (\d+) odd after \(([0-9.e+-]+) s\)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("models", nargs="*")
    args = ap.parse_args()
    gmsh = os.path.join(args.build, "gmsh-build", "gmsh")
    models = args.models
    if not models:
        bench = os.path.join(args.build, "gmsh-4.13.1", "benchmarks")
        models = [os.path.join(bench, m) for m in
                  ["step/mambo_s34.step", "step/Block.stp", "statreport/A319.brep",
                   "statreport/15_cylinder_head.brep", "step/SampleCrankshaft4A.stp"]]
        models += sorted(glob.glob(os.path.join(ROOT, "..", "shared", "models", "i*.step")))
    print("| model | surfaces | odd before | " +
          " | ".join("%s: flips / cost" % n for _, n in METHODS) + " | min-cost solve (s) |")
    print("|---|---|---|" + "---|" * len(METHODS) + "---|")
    totals = {m: [0, 0.0] for m, _ in METHODS}
    for model in models:
        cells, surfaces, odd, solve = [], "-", "-", "-"
        for method, _ in METHODS:
            out = os.path.join("/tmp", "parity_models.msh")
            try:
                p = subprocess.run([gmsh, model, "-2", "-algo", "quadflow", "-setnumber",
                                    "Mesh.QuadflowParity", str(method), "-o", out],
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                                   timeout=args.timeout, stdin=subprocess.DEVNULL)
                m = LINE.search(p.stdout)
            except subprocess.TimeoutExpired:
                m = None
            if not m:
                cells.append("failed")
                continue
            surfaces, odd = m.group(2), m.group(1)
            flips, cost = int(m.group(3)), float(m.group(4))
            totals[method][0] += flips
            totals[method][1] += cost
            cells.append("%d / %.3f" % (flips, cost))
            if method == 1:
                solve = m.group(6)
        print("| %s | %s | %s | %s | %s |" % (os.path.basename(model).split(".")[0], surfaces,
                                             odd, " | ".join(cells), solve), flush=True)
    print("| total | | | " + " | ".join("%d / %.3f" % tuple(totals[m]) for m, _ in METHODS)
          + " | |")


if __name__ == "__main__":
    main()
