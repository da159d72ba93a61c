#!/usr/bin/env python3
"""Proves that a change leaves quadflow's meshes as they were: meshes a set of CAD models with
one gmsh executable into a folder, then compares two such folders file by file.

  python3 scripts/same_meshes.py mesh --gmsh build/gmsh-build/gmsh --out DIR [--jobs 2]
                                       [--timeout 600] [--set OPTION VALUE ...] [MODEL ...]
  python3 scripts/same_meshes.py compare DIR_BEFORE DIR_AFTER

Default models: every CAD file of the Gmsh source's benchmarks/ folder (--benchmarks; the
.gz ones decompressed, as test_sweep.py does) and, when it exists, ../shared/models (not its
failing/ folder, whose runs do not end). Each model is meshed twice, each time in its own process with a time limit: at
Gmsh's default size (what the sweep test does) and at 2% of its bounding-box diagonal (what
benchmarks/compare.py does), so that patterns, Packing of Parallelograms and the finish all
run. DIR gets <model>-default.msh, <model>-2pct.msh and, per run, a .log and the exit code
in runs.csv.

compare: a pair of meshes is "identical" when the files are byte for byte the same,
"reordered" when every entity has the same nodes (sorted by coordinates, exactly) and the same
element counts but the file lists them in another order, "rounding" when the nodes differ by at
most 1e-8 of the diagonal (tests/gmsh/qftest.mesh_difference), and "DIFFERENT" otherwise; a run that wrote no mesh on one side but not the other, or ended with
another exit code, is "DIFFERENT" too. Exits 1 when any pair is DIFFERENT.
"""
import argparse
import concurrent.futures
import csv
import glob
import gzip
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CAD = re.compile(r"\.(step|stp|brep|iges|igs)(\.gz)?$", re.I)
# the same fraction of the diagonal as benchmarks/compare.py's default --size
SIZE_FRACTION = 0.02
ROUNDING = 1e-8


def default_models(bench):
    models = sorted(p for p in glob.glob(os.path.join(bench, "**", "*"), recursive=True)
                    if CAD.search(p) and os.path.isfile(p))
    # not failing/: those files are there because runs on them do not end
    shared = os.path.join(ROOT, "..", "shared", "models")
    models += sorted(p for p in glob.glob(os.path.join(shared, "*"))
                     if CAD.search(p) and os.path.isfile(p))
    return models


def model_name(path):
    """A file name for the model, unique across folders (benchmarks has Block twice)."""
    parts = os.path.normpath(path).split(os.sep)
    return re.sub(r"\W+", "_", "_".join(parts[-2:]))


def unpacked(path, work):
    if not path.endswith(".gz"):
        return path
    out = os.path.join(work, "models", os.path.basename(path)[:-3])
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with gzip.open(path, "rb") as src, open(out, "wb") as dst:
        shutil.copyfileobj(src, dst)
    return out


def diagonal(gmsh_exe, model, timeout):
    """The model's bounding-box diagonal, read by the gmsh.py next to the executable, in a
    process of its own (a reader that crashes or hangs must not stop the others)."""
    script = ("import gmsh, sys\n"
              "gmsh.initialize(readConfigFiles=False)\n"
              "gmsh.option.setNumber('General.Terminal', 0)\n"
              "gmsh.open(sys.argv[1])\n"
              "b = gmsh.model.getBoundingBox(-1, -1)\n"
              "print(sum((b[i + 3] - b[i]) ** 2 for i in range(3)) ** 0.5)\n")
    env = build_env(gmsh_exe)
    try:
        p = subprocess.run([sys.executable, "-c", script, model], stdout=subprocess.PIPE,
                           stderr=subprocess.DEVNULL, text=True, timeout=timeout, env=env,
                           stdin=subprocess.DEVNULL)
        return float(p.stdout.split()[-1]) if p.returncode == 0 and p.stdout.split() else None
    except (subprocess.TimeoutExpired, ValueError):
        return None


def build_env(gmsh_exe):
    """The environment of a run of that build: its libgmsh and Python module before any other.
    A copy of a build (to mesh with it while the tree is built again) holds a gmsh whose
    RUNPATH still names the original folder, which the rebuild changes under the runs."""
    env = dict(os.environ)
    here = os.path.dirname(os.path.abspath(gmsh_exe))
    env["PYTHONPATH"] = here
    env["LD_LIBRARY_PATH"] = os.pathsep.join(
        [here] + [p for p in env.get("LD_LIBRARY_PATH", "").split(os.pathsep) if p])
    return env


def mesh_one(gmsh_exe, model, out, timeout, options=()):
    """Both runs of one model, with the Gmsh number options given (name, value); returns the
    rows of runs.csv."""
    name = model_name(model)
    path = unpacked(model, out)
    diag = diagonal(gmsh_exe, path, timeout)
    runs = [("default", [])]
    if diag:
        runs.append(("2pct", ["-setnumber", "Mesh.MeshSizeMax", repr(SIZE_FRACTION * diag)]))
    rows = []
    for label, extra in runs:
        msh = os.path.join(out, "%s-%s.msh" % (name, label))
        if os.path.exists(msh):
            os.remove(msh)
        cmd = [gmsh_exe, path, "-2", "-algo", "quadflow", "-nt", "1", "-o", msh] + extra + \
            [a for name, value in options for a in ("-setnumber", name, value)]
        try:
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, errors="replace", timeout=timeout,
                               stdin=subprocess.DEVNULL, env=build_env(gmsh_exe))
            code, log = str(p.returncode), p.stdout
        except subprocess.TimeoutExpired as e:
            out_text = e.stdout or b""
            code = "timeout"
            log = out_text.decode(errors="replace") if isinstance(out_text, bytes) else out_text
        with open(msh[:-4] + ".log", "w") as f:
            f.write(log)
        rows.append({"run": "%s-%s" % (name, label), "exit": code,
                     "msh": os.path.basename(msh) if os.path.exists(msh) else ""})
    return rows


def mesh(args):
    os.makedirs(args.out, exist_ok=True)
    models = args.models or default_models(args.benchmarks)
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(mesh_one, args.gmsh, m, args.out, args.timeout, args.set)
                   for m in models]
        for k, f in enumerate(futures):
            for r in f.result():
                rows.append(r)
                print("[%d/%d] %-50s exit %s" % (k + 1, len(models), r["run"], r["exit"]),
                      flush=True)
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["run", "exit", "msh"])
        w.writeheader()
        w.writerows(rows)
    print("%d runs of %d models in %s" % (len(rows), len(models), args.out))


def same_bytes(path_a, path_b):
    with open(path_a, "rb") as fa, open(path_b, "rb") as fb:
        return fa.read() == fb.read()


def read_runs(folder):
    with open(os.path.join(folder, "runs.csv"), newline="") as f:
        return {r["run"]: r for r in csv.DictReader(f)}


def compare(args):
    sys.path.insert(0, os.path.join(ROOT, "tests", "gmsh"))
    os.environ.setdefault("GMSH_EXE", "gmsh")
    os.environ.setdefault("GMSH_PYDIR", args.gmsh_pydir)
    import qftest
    before, after = read_runs(args.before), read_runs(args.after)
    counts = {"identical": 0, "reordered": 0, "rounding": 0, "DIFFERENT": 0,
              "no mesh on either side": 0}
    for run in sorted(set(before) | set(after)):
        a, b = before.get(run), after.get(run)
        if a is None or b is None:
            verdict, detail = "DIFFERENT", "run only in " + (args.after if a is None
                                                              else args.before)
        elif a["exit"] != b["exit"] or bool(a["msh"]) != bool(b["msh"]):
            verdict, detail = "DIFFERENT", "exit %s / %s, mesh %s / %s" % (
                a["exit"], b["exit"], bool(a["msh"]), bool(b["msh"]))
        elif not a["msh"]:
            verdict, detail = "no mesh on either side", "exit %s" % a["exit"]
        else:
            pa, pb = os.path.join(args.before, a["msh"]), os.path.join(args.after, b["msh"])
            try:
                d = None if same_bytes(pa, pb) else qftest.mesh_difference(pa, pb)
            except Exception as e:  # a mesh Gmsh cannot read back
                d = "unreadable: %s" % e
                try:
                    qftest.gmsh.finalize()
                except Exception:
                    pass
            if isinstance(d, str):
                verdict, detail = "DIFFERENT", d
            elif same_bytes(pa, pb):
                verdict, detail = "identical", ""
            elif d == 0.:
                verdict, detail = "reordered", "the same nodes and counts, listed in another order"
            elif d is not None and d <= ROUNDING:
                verdict, detail = "rounding", "nodes apart by %.3g of the diagonal" % d
            else:
                verdict, detail = "DIFFERENT", ("entities or counts differ" if d is None else
                                                "nodes apart by %.3g of the diagonal" % d)
        counts[verdict] += 1
        if verdict != "identical":
            print("%-10s %-50s %s" % (verdict, run, detail), flush=True)
    print(", ".join("%d %s" % (n, v) for v, n in counts.items()))
    return 1 if counts["DIFFERENT"] else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    m = sub.add_parser("mesh", help="mesh every model into a folder")
    m.add_argument("--gmsh", default=os.path.join(ROOT, "build", "gmsh-build", "gmsh"))
    m.add_argument("--out", required=True)
    m.add_argument("--benchmarks", default=os.path.join(ROOT, "build", "gmsh-4.13.1", "benchmarks"),
                   help="the Gmsh source's benchmarks folder")
    m.add_argument("--jobs", type=int, default=2)
    m.add_argument("--timeout", type=float, default=600)
    m.add_argument("--set", nargs=2, action="append", default=[], metavar=("OPTION", "VALUE"),
                   help="a Gmsh number option for every run, e.g. --set Mesh.QuadflowTopology 0 "
                        "(repeatable): to prove that a new stage, switched off, changes nothing")
    m.add_argument("models", nargs="*")
    c = sub.add_parser("compare", help="compare two folders made by mesh")
    c.add_argument("before")
    c.add_argument("after")
    c.add_argument("--gmsh-pydir", default=os.path.join(ROOT, "build", "gmsh-build"),
                   help="where gmsh.py is, to read the meshes back")
    args = ap.parse_args()
    if args.command == "mesh":
        mesh(args)
        return 0
    return compare(args)


if __name__ == "__main__":
    sys.exit(main())
