"""Robustness sweep: every CAD file of the Gmsh source's benchmarks/ folder (STEP, BREP,
IGES, the .gz ones decompressed first, as a user would), meshed with quadflow by the gmsh
executable, each in its own process with a time limit.

Each file ends in one of: "meshed" (exit 0, every surface meshed, no invalid element),
"unreadable" (Gmsh itself cannot load it: non-zero exit with an error, and `gmsh -0` fails
on it too), or a failure: "crash" (killed by a signal), "timeout", "error" (non-zero exit on
a file Gmsh loads), "invalid" (an inverted element or an unmeshed surface in the written
mesh). The test prints the table and fails on a crash, a timeout or an error on a file Gmsh
loads, and on a regression against sweep_expected.csv, which records for each file the
outcome of the last accepted run: "meshed" (must stay meshed), "fragile" (meshed with an
element of SICN below 0.05, or invalid: a small change elsewhere may tip it either way) or
"invalid" (a known failure, listed in every run until it is fixed).

With --same-as M, every mesh written must also be the one written with -nt M (the M-thread
sweep's file, or one made here when that sweep has not run): byte-identical, or apart by
rounding only (nodes within 1e-8 of the diagonal, the same counts), which is reported.

  test_sweep.py [--threads N] [--same-as M] [--timeout S] [--update] [FILE ...]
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
import time

import qftest
from qftest import check

HERE = os.path.dirname(os.path.abspath(__file__))
EXPECTED = os.path.join(HERE, "sweep_expected.csv")
CAD = (".step", ".stp", ".brep", ".iges", ".igs")


def cad_files():
    files = []
    for path in glob.glob(os.path.join(qftest.BENCHMARKS, "**", "*"), recursive=True):
        name = path.lower()
        if name.endswith(".gz"):
            name = name[:-3]
        if name.endswith(CAD) and os.path.isfile(path):
            files.append(os.path.relpath(path, qftest.BENCHMARKS))
    return sorted(files)


def local_copy(rel, work):
    """The file to give gmsh: the benchmark itself, or its decompressed copy."""
    path = os.path.join(qftest.BENCHMARKS, rel)
    if not rel.endswith(".gz"):
        return path
    out = os.path.join(work, re.sub(r"\W", "_", rel[:-3]) + os.path.splitext(rel[:-3])[1])
    with gzip.open(path, "rb") as src, open(out, "wb") as dst:
        shutil.copyfileobj(src, dst)
    return out


def run(args, timeout):
    try:
        p = subprocess.run([qftest.GMSH_EXE] + args, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, errors="replace",
                           timeout=timeout, stdin=subprocess.DEVNULL)
        return p.returncode, p.stdout
    except subprocess.TimeoutExpired as e:
        out = e.stdout or ""
        return None, out.decode(errors="replace") if isinstance(out, bytes) else out


def msh_path(rel, work, threads):
    return os.path.join(work, re.sub(r"\W", "_", rel) + "-nt%d.msh" % threads)


def sweep_one(rel, work, timeout, threads):
    t0 = time.time()
    model = local_copy(rel, work)
    msh = msh_path(rel, work, threads)
    if os.path.exists(msh):
        os.remove(msh)
    code, log = run([model, "-2", "-algo", "quadflow", "-nt", str(threads), "-o", msh],
                    timeout)
    seconds = time.time() - t0
    row = {"file": rel, "seconds": "%.1f" % seconds, "quads": "", "triangles": "",
           "min_sicn": "", "detail": ""}
    if code is None or code < 0:
        # the log, for whoever looks into it (a crash seen once in CI is hard to reproduce)
        saved = os.path.join(work, re.sub(r"\W", "_", rel) + "-nt%d.log" % threads)
        with open(saved, "w") as f:
            f.write(log or "")
        row["outcome"] = "timeout" if code is None else "crash"
        row["detail"] = ("" if code is None else "signal %d, " % -code) + "log: " + saved
        print("last lines of %s:\n%s" % (rel, "\n".join((log or "").splitlines()[-15:])),
              flush=True)
        return row
    errors = re.findall(r"^Error\s*:\s*(.*)$", log, re.M)
    if code != 0:
        load, _ = run([model, "-0", "-o", os.path.join(work, "load.msh")], timeout)
        row["outcome"] = "unreadable" if load != 0 else "error"
        row["detail"] = (errors[0] if errors else "exit %d" % code)[:80]
        return row
    if not os.path.exists(msh):
        row["outcome"] = "error"
        row["detail"] = "no mesh written"
        return row
    row["outcome"] = "written"
    row["msh"] = msh
    return row


def same_as(rel, work, timeout, threads, reference):
    """How far the mesh written for rel is from the -nt reference one (see
    qftest.mesh_difference: 0. when byte-identical, None when its structure differs)."""
    mine = msh_path(rel, work, threads)
    ref = msh_path(rel, work, reference)
    if not os.path.exists(ref):
        run([local_copy(rel, work), "-2", "-algo", "quadflow", "-nt", str(reference),
             "-o", ref], timeout)
    if not os.path.exists(ref):
        return None
    return qftest.mesh_difference(mine, ref)


def measure(row):
    """Reads a written mesh back (in the main thread: gmsh.initialize installs a signal
    handler) and classifies it."""
    qftest.gmsh.initialize(readConfigFiles=False)
    qftest.gmsh.option.setNumber("General.Terminal", 0)
    qftest.gmsh.open(row.pop("msh"))
    stats = qftest.surface_stats()
    qftest.gmsh.finalize()
    quads = sum(s["quads"] for s in stats)
    tris = sum(s["triangles"] for s in stats)
    empty = [s["tag"] for s in stats if s["quads"] + s["triangles"] + s["other"] == 0]
    sicn = [s["min_sicn"] for s in stats if s["min_sicn"] is not None]
    row.update({"quads": quads, "triangles": tris,
                "min_sicn": "%.3f" % min(sicn) if sicn else ""})
    if empty or not sicn or min(sicn) <= 0:
        row["outcome"] = "invalid"
        row["detail"] = ("unmeshed surfaces %s" % empty[:5]) if empty else "inverted element"
    else:
        row["outcome"] = "meshed"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=1, help="gmsh -nt")
    ap.add_argument("--jobs", type=int, default=2, help="files meshed at the same time")
    ap.add_argument("--same-as", type=int, default=0,
                    help="require the meshes of -nt SAME_AS (byte for byte, or rounding only)")
    ap.add_argument("--timeout", type=float, default=300.)
    ap.add_argument("--update", action="store_true", help="rewrite sweep_expected.csv")
    ap.add_argument("files", nargs="*")
    args = ap.parse_args()
    files = args.files or cad_files()
    work = os.path.join(qftest.OUT, "sweep")
    os.makedirs(work, exist_ok=True)
    expected = {}
    if os.path.exists(EXPECTED):
        with open(EXPECTED) as f:
            expected = {r["file"]: r["outcome"] for r in csv.DictReader(f)}

    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(lambda f: sweep_one(f, work, args.timeout, args.threads), files))
    written = [r["file"] for r in rows if r["outcome"] == "written"]
    for r in rows:
        if r["outcome"] == "written":
            measure(r)
    if args.same_as:
        # byte-identical is the aim; a rounding difference (qftest.ROUNDING) is reported but
        # allowed (src/gmsh/README.md)
        exact, close = 0, []
        for f in written:
            d = same_as(f, work, args.timeout, args.threads, args.same_as)
            if d == 0.:
                exact += 1
            elif d is not None and d <= qftest.ROUNDING:
                close.append("%s (%.1e of the diagonal)" % (f, d))
            else:
                check(False, "%s: the mesh of -nt %d is the one of -nt %d (%s)"
                      % (f, args.threads, args.same_as,
                         "other entities or counts" if d is None else "%.1e" % d))
        print("meshes of -nt %d against -nt %d: %d of %d byte-identical; the same up to "
              "rounding: %s" % (args.threads, args.same_as, exact, len(written),
                                "; ".join(close) or "none"))
        check(written and exact + len(close) == len(written),
              "%d of %d meshes of -nt %d are those of -nt %d" %
              (exact + len(close), len(written), args.threads, args.same_as))

    print("| file | outcome | s | quads | triangles | min SICN | detail |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %s | %s | %s | %s | %s | %s |" % (r["file"], r["outcome"], r["seconds"],
              r["quads"], r["triangles"], r["min_sicn"], r["detail"]))
    counts = {}
    for r in rows:
        counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
    print("outcomes: %s" % ", ".join("%d %s" % (n, o) for o, n in sorted(counts.items())))
    with open(os.path.join(qftest.OUT, "sweep-nt%d.csv" % args.threads), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["file", "outcome", "seconds", "quads", "triangles",
                                          "min_sicn", "detail"])
        w.writeheader()
        w.writerows(rows)

    known = []
    for r in rows:
        check(r["outcome"] in ("meshed", "unreadable", "invalid"),
              "%s: no crash, timeout or error (%s %s)" % (r["file"], r["outcome"], r["detail"]))
        was = expected.get(r["file"])
        if was == "meshed":
            check(r["outcome"] == "meshed", "%s meshed before and still does (%s %s)"
                  % (r["file"], r["outcome"], r["detail"]))
        elif was == "unreadable":
            check(r["outcome"] == "unreadable", "%s: still reported unreadable" % r["file"])
        elif was is None:
            check(r["outcome"] in ("meshed", "unreadable"),
                  "%s (new): meshed or unreadable (%s %s)" % (r["file"], r["outcome"],
                                                             r["detail"]))
        if r["outcome"] == "invalid":
            known.append("%s (%s)" % (r["file"], r["detail"]))
    print("known failures this run (%d): %s" % (len(known), "; ".join(known) or "none"))
    if args.update and not args.files:
        with open(EXPECTED, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["file", "outcome"])
            for r in rows:
                outcome = r["outcome"]
                if outcome == "meshed" and r["min_sicn"] and float(r["min_sicn"]) < 0.05:
                    outcome = "fragile"
                w.writerow([r["file"], outcome])
    qftest.finish()


if __name__ == "__main__":
    main()
