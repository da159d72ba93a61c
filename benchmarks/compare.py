#!/usr/bin/env python3
"""Meshes CAD models with quadflow and with Gmsh's own quad methods from the same build, side
by side, each run in its own process with a time limit, and prints a Markdown table.

  python3 benchmarks/compare.py [--build build] [--size 0.02] [--timeout 600]
                                [--csv out.csv] [MODEL ...]

Default models: the STEP/BREP files of the Gmsh source's benchmarks/ folder used by the tests,
plus ../shared/models when it exists. The target size is a fraction of the bounding-box
diagonal (Mesh.MeshSizeMax). Quasi-structured quad (11) and Frontal + Blossom + subdivision end
with a midpoint subdivision that halves the size, so they get twice the size.
"""
import argparse
import csv
import glob
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

METHODS = [
    # name, arguments, size multiplier
    ("quadflow", ["-algo", "quadflow"], 1.0),
    ("QQS (11)", ["-algo", "quadqs"], 2.0),
    ("PoP + Blossom (9)", ["-algo", "pack", "-setnumber", "Mesh.RecombineAll", "1"], 1.0),
    ("Frontal + Blossom + subdiv. (6)", ["-algo", "front2d", "-setnumber", "Mesh.RecombineAll",
                                        "1", "-setnumber", "Mesh.SubdivisionAlgorithm", "1"],
     2.0),
]


def diagonal(gmsh, path):
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
    n = len(gmsh.model.getEntities(2))
    gmsh.finalize()
    return ((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2) ** 0.5, n


def measure(gmsh, msh):
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(msh)
    quads = tris = invalid = empty = 0
    sicn = []
    for _, tag in gmsh.model.getEntities(2):
        types, elements, _ = gmsh.model.mesh.getElements(2, tag)
        if sum(len(e) for e in elements) == 0:
            empty += 1
        for t, tags in zip(types, elements):
            if t == 3:
                quads += len(tags)
            elif t == 2:
                tris += len(tags)
            if len(tags):
                q = gmsh.model.mesh.getElementQualities(list(tags), "minSICN")
                sicn.extend(q)
                invalid += sum(1 for v in q if v <= 0)
    gmsh.finalize()
    sicn.sort()
    return {"quads": quads, "triangles": tris, "invalid": invalid, "unmeshed": empty,
            "sicn_min": sicn[0] if sicn else float("nan"),
            "sicn_avg": sum(sicn) / len(sicn) if sicn else float("nan"),
            "sicn_p5": sicn[len(sicn) // 20] if sicn else float("nan")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--size", type=float, default=0.02, help="fraction of the diagonal")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--csv", default=os.path.join(ROOT, "build", "benchmark.csv"))
    ap.add_argument("--methods", default="",
                    help="comma-separated prefixes of the method names to run (default: all)")
    ap.add_argument("models", nargs="*")
    args = ap.parse_args()
    gmsh_exe = os.path.join(args.build, "gmsh-build", "gmsh")
    sys.path.insert(0, os.path.join(args.build, "gmsh-build"))
    import gmsh

    models = args.models
    if not models:
        bench = os.path.join(args.build, "gmsh-4.13.1", "benchmarks")
        models = [os.path.join(bench, m) for m in
                  ["step/mambo_s34.step", "step/periodic_u_cst.step", "step/cube_filet.stp",
                   "step/part.step", "brep/cylinder.brep", "brep/test_11551.brep"]]
        models += sorted(glob.glob(os.path.join(ROOT, "..", "shared", "models", "*.st*p")))
    work = os.path.join(args.build, "benchmark-meshes")
    os.makedirs(work, exist_ok=True)

    rows = []
    for k, model in enumerate(models):
        name = os.path.basename(model).split(".")[0]
        diag, nsurf = diagonal(gmsh, model)
        for method, margs, mult in METHODS:
            if args.methods and not any(method.lower().startswith(m.strip().lower())
                                        for m in args.methods.split(",")):
                continue
            out = os.path.join(work, "%s-%s.msh" % (name, re.sub(r"\W+", "_", method)))
            if os.path.exists(out):
                os.remove(out)
            size = args.size * diag * mult
            cmd = [gmsh_exe, model, "-2", "-setnumber", "Mesh.MeshSizeMax", str(size),
                   "-o", out] + margs
            t0 = time.time()
            try:
                p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   text=True, errors="replace", timeout=args.timeout, stdin=subprocess.DEVNULL)
                status = "ok" if p.returncode == 0 else "exit %d" % p.returncode
                log = p.stdout
            except subprocess.TimeoutExpired:
                status, log = "timeout", ""
            seconds = time.time() - t0
            row = {"model": name, "surfaces": nsurf, "method": method, "status": status,
                   "seconds": seconds}
            flips = re.findall(r"Quadflow: parity.*?(\d+) curves flipped", log)
            row["parity_flips"] = int(flips[-1]) if flips else ""
            if os.path.exists(out):
                row.update(measure(gmsh, out))
            rows.append(row)
            print("[%d/%d] %-24s %-32s %-8s %6.1fs quads %s tris %s invalid %s min SICN %s"
                  % (k + 1, len(models), name, method, status, seconds, row.get("quads"),
                     row.get("triangles"), row.get("invalid"),
                     "%.3f" % row["sicn_min"] if "sicn_min" in row else "-"), flush=True)

    keys = ["model", "surfaces", "method", "status", "seconds", "quads", "triangles", "invalid",
            "unmeshed", "sicn_min", "sicn_avg", "sicn_p5", "parity_flips"]
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    print()
    print("| model | method | status | time (s) | quads | triangles | invalid | min SICN "
          "| mean SICN | flips |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        f = lambda k, fmt="%s": (fmt % r[k]) if k in r and r[k] != "" else "-"
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["model"], r["method"], r["status"], f("seconds", "%.1f"), f("quads"),
            f("triangles"), f("invalid"), f("sicn_min", "%.3f"), f("sicn_avg", "%.3f"),
            f("parity_flips")))
    # per method: failures, models with triangles or inverted elements, medians
    print()
    print("| method | models | failed | with triangles | with inverted elements "
          "| median min SICN | median mean SICN | median time (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for method, _, _ in METHODS:
        rs = [r for r in rows if r["method"] == method]
        failed = sum(1 for r in rs if r["status"] != "ok" or r.get("unmeshed", 0))
        with_tris = sum(1 for r in rs if r.get("triangles", 0) > 0)
        inverted = sum(1 for r in rs if r.get("invalid", 0) > 0)
        med = lambda v: sorted(v)[len(v) // 2] if v else float("nan")
        print("| %s | %d | %d | %d | %d | %.3f | %.3f | %.2f |" % (
            method, len(rs), failed, with_tris, inverted,
            med([r["sicn_min"] for r in rs if "sicn_min" in r]),
            med([r["sicn_avg"] for r in rs if "sicn_avg" in r]),
            med([r["seconds"] for r in rs])))
    # time ratios quadflow / other, per model
    print()
    for method, _, _ in METHODS[1:]:
        ratios = []
        for r in rows:
            if r["method"] != "quadflow" or r["status"] != "ok":
                continue
            o = [x for x in rows if x["model"] == r["model"] and x["method"] == method
                 and x["status"] == "ok"]
            if o:
                ratios.append(r["seconds"] / o[0]["seconds"])
        if ratios:
            ratios.sort()
            print("time quadflow / %s: median %.2f over %d models" %
                  (method, ratios[len(ratios) // 2], len(ratios)))
    print("wrote " + args.csv)


if __name__ == "__main__":
    main()
