"""Robustness sweep of every CAD file of the Gmsh source's benchmarks/ folder (60 STEP, BREP
and IGES files, the .gz ones decompressed), each meshed with quadflow by the gmsh executable in
its own process with a time limit, classified by benchmarks/sweep.py (ok / triangles /
inverted / unmeshed / error / crash / timeout).

It fails, on every file:
- on a crash, a timeout, an inverted element, a surface without elements, or an error
  without a message;
- on an error where sweep_expected.csv does not record one (a file Gmsh cannot read);
- on more triangles than sweep_expected.csv records for the file (0 for most), and on
  triangles the log does not explain (each surface that keeps triangles is named in a
  warning, or in the Info line of the user's settings);
- on a slowdown: more than SLOWDOWN times the recorded seconds plus SLACK.
The files that keep triangles today are listed in every run. `--update` rewrites
sweep_expected.csv from the run (outcome, triangles, seconds); do it when a change is meant to
change them, and say so in the commit.

With --same-as M, every mesh written must also be the one written with -nt M (the M-thread
sweep's file, or one made here when that sweep has not run): byte-identical, or apart by
rounding only (nodes within 1e-8 of the diagonal, the same counts), which is reported.

  test_sweep.py [--threads N] [--jobs J] [--same-as M] [--timeout S] [--update] [FILE ...]
"""
import argparse
import csv
import os
import re
import sys

import qftest
from qftest import check

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "benchmarks"))
import sweep  # noqa: E402

EXPECTED = os.path.join(HERE, "sweep_expected.csv")
# a run may take this many times its recorded seconds, plus SLACK, before it is a slowdown:
# wide enough for a loaded CI machine (runs here vary by up to 2x), narrow enough to catch a
# stage that loops
SLOWDOWN = 3.
SLACK = 10.
ALWAYS_FAILS = ("crash", "timeout", "inverted", "unmeshed", "error (silent)")


def read_expected():
    if not os.path.exists(EXPECTED):
        return {}
    with open(EXPECTED) as f:
        return {r["file"]: r for r in csv.DictReader(f)}


def explained(row):
    """True when the log names the surfaces that keep triangles (quadflow's warnings)."""
    with open(row["log"]) as f:
        log = f.read()
    named = len(re.findall(r"Quadflow: surface \d+ keeps \d+ triangle", log))
    return named > 0 or "keep triangles as the user's settings ask" in log


def check_row(r, was):
    """The expectations on one file's row; was: its row in sweep_expected.csv, or None."""
    f, outcome = r["file"], r["outcome"]
    check(outcome not in ALWAYS_FAILS, "%s: no crash, timeout, inverted element, unmeshed "
          "surface or silent error (%s %s)" % (f, outcome, r["detail"]))
    if outcome == "error":
        check(was is not None and was["outcome"] == "error",
              "%s: an error only where one is recorded (a file Gmsh cannot read): %s"
              % (f, r["detail"]))
        return
    if was is not None and was["outcome"] == "error":
        print("%s: meshed where an error was recorded (%s): run --update" % (f, outcome))
    allowed = int(was.get("triangles") or 0) if was else 0
    triangles = int(r.get("triangles") or 0)
    check(triangles <= allowed, "%s: at most the %d triangles recorded (%d)"
          % (f, allowed, triangles))
    if triangles:
        check(explained(r), "%s: the log names the surfaces that keep its %d triangles"
              % (f, triangles))
    if was is not None and was.get("seconds"):
        limit = SLOWDOWN * float(was["seconds"]) + SLACK
        check(r["seconds"] <= limit, "%s: %.1f s, at most %.0f x the %s s recorded + %.0f s"
              % (f, r["seconds"], SLOWDOWN, was["seconds"], SLACK))


def check_same_as(rows, args, reference):
    """Every mesh of this sweep is the one of the -nt reference sweep (see module doc)."""
    ref_out = os.path.join(qftest.OUT, "sweep-nt%d" % reference)
    exact, close, compared = 0, [], 0
    for r in rows:
        if r["outcome"] not in ("ok", "triangles"):
            continue
        mine = sweep.output_stem(args.out, r["file"]) + ".msh"
        ref = sweep.output_stem(ref_out, r["file"]) + ".msh"
        if not os.path.exists(ref):
            os.makedirs(os.path.dirname(ref), exist_ok=True)
            model = sweep.readable_copy(os.path.join(qftest.BENCHMARKS, r["file"]),
                                        os.path.dirname(ref))
            sweep.run_one(args.gmsh, model, ref, sweep.QUADFLOW, None, args.timeout,
                          reference)
        compared += 1
        d = qftest.mesh_difference(mine, ref) if os.path.exists(ref) else None
        if d == 0.:
            exact += 1
        elif d is not None and d <= qftest.ROUNDING:
            close.append("%s (%.1e of the diagonal)" % (r["file"], d))
        else:
            check(False, "%s: the mesh of -nt %d is the one of -nt %d (%s)"
                  % (r["file"], args.threads, reference,
                     "other entities or counts" if d is None else "%.1e" % d))
    print("meshes of -nt %d against -nt %d: %d of %d byte-identical; the same up to "
          "rounding: %s" % (args.threads, reference, exact, compared, "; ".join(close) or "none"))
    check(compared and exact + len(close) == compared, "%d of %d meshes of -nt %d are those "
          "of -nt %d" % (exact + len(close), compared, args.threads, reference))


def update(rows):
    with open(EXPECTED, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["file", "outcome", "triangles", "seconds"])
        for r in rows:
            w.writerow([r["file"], r["outcome"], r.get("triangles", ""), "%.1f" % r["seconds"]])
    print("wrote %s" % EXPECTED)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=1, help="gmsh -nt")
    ap.add_argument("--jobs", type=int, default=2, help="files meshed at the same time")
    ap.add_argument("--same-as", type=int, default=0,
                    help="require the meshes of -nt SAME_AS (byte for byte, or rounding only)")
    ap.add_argument("--timeout", type=float, default=300.)
    ap.add_argument("--update", action="store_true", help="rewrite sweep_expected.csv")
    ap.add_argument("files", nargs="*", help="files under the benchmarks folder (default all)")
    mine = ap.parse_args()
    args = sweep.parse(["--gmsh", qftest.GMSH_EXE, "--timeout", str(mine.timeout),
                        "--jobs", str(mine.jobs), "--threads", str(mine.threads),
                        "--out", os.path.join(qftest.OUT, "sweep-nt%d" % mine.threads),
                        qftest.BENCHMARKS])
    files = sweep.cad_files([qftest.BENCHMARKS])
    if mine.files:
        files = [f for f in files if f[0] in mine.files]
    check(len(files) >= len(mine.files) and files, "%d CAD files to sweep" % len(files))
    rows = sweep.sweep(files, args, qftest.gmsh)
    sweep.write(rows, args)

    expected = read_expected()
    for r in rows:
        check_row(r, expected.get(r["file"]))
    if mine.same_as:
        check_same_as(rows, args, mine.same_as)
    kept = ["%s (%s)" % (r["file"], r["triangles"]) for r in rows if r["outcome"] == "triangles"]
    print("files that keep triangles this run (%d): %s" % (len(kept), "; ".join(kept) or "none"))
    if mine.update and not mine.files:
        update(rows)
    qftest.finish()


if __name__ == "__main__":
    main()
