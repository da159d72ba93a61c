#!/usr/bin/env python3
"""Robustness sweep: every CAD file under the given folders (STEP, BREP, IGES; the .gz ones
decompressed first, as a user would) meshed with quadflow, each file in its own process with
a time limit, and classified:

  ok         exit 0, every surface meshed, quads only, no inverted element
  triangles  as ok, but some surface keeps triangles
  inverted   an element of SICN <= 0 in the written mesh
  unmeshed   a surface without elements in the written mesh (or no mesh written)
  error      non-zero exit with an error message (a clean failure: the file, or a surface
             every method fails on, is named); "error (silent)" when no message says why
  crash      killed by a signal
  timeout    still running at the limit (killed with its process group)

With --qqs, quasi-structured quad (algorithm 11) meshes each file too, right after quadflow in
the same worker, at twice the size (it halves it by a subdivision, as benchmarks/compare.py
does), and the table gives its outcome, time and the time ratio.

  python3 benchmarks/sweep.py [--build build] [--timeout 300] [--jobs 2] [--size F]
                              [--qqs] [--out build/sweep] PATH ...

PATH: folders (searched recursively) or files. --size: Mesh.MeshSizeMax as a fraction of the
bounding-box diagonal (default: Gmsh's own sizes). Writes sweep.csv and sweep.md into --out and
prints the Markdown table and the count per outcome. tests/gmsh/test_sweep.py runs it on the
Gmsh benchmarks against recorded expectations.
"""
import argparse
import concurrent.futures
import csv
import glob
import gzip
import os
import re
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import compare  # noqa: E402  (run_timed, measure, diagonal)

CAD = re.compile(r"\.(step|stp|brep|iges|igs)(\.gz)?$", re.I)
OUTCOMES = ["ok", "triangles", "inverted", "unmeshed", "error", "error (silent)", "crash",
            "timeout"]
QQS = ["-algo", "quadqs"]
QUADFLOW = ["-algo", "quadflow"]
# QQS ends with a midpoint subdivision that halves its size (benchmarks/compare.py)
QQS_SIZE_FACTOR = 2.


def cad_files(paths):
    """The CAD files under paths (folders searched recursively), as (label, path); the label
    is the path relative to the folder given, or the file's name."""
    files = []
    for p in paths:
        if os.path.isdir(p):
            for f in sorted(glob.glob(os.path.join(p, "**", "*"), recursive=True)):
                if CAD.search(f) and os.path.isfile(f):
                    files.append((os.path.relpath(f, p), f))
        else:
            files.append((os.path.basename(p), p))
    return files


def readable_copy(path, work):
    """The file to give gmsh: the file itself, or its decompressed copy in work."""
    if not path.lower().endswith(".gz"):
        return path
    out = os.path.join(work, re.sub(r"\W", "_", path[:-3]) + os.path.splitext(path[:-3])[1])
    with gzip.open(path, "rb") as src, open(out, "wb") as dst:
        shutil.copyfileobj(src, dst)
    return out


def first_error(log):
    errors = re.findall(r"^Error\s*:\s*(.*)$", log, re.M)
    return errors[0][:100] if errors else ""


def run_one(gmsh_exe, model, msh, method_args, size, timeout, threads):
    """One gmsh run; returns (status of compare.run_timed, log, seconds)."""
    if os.path.exists(msh):
        os.remove(msh)
    cmd = [gmsh_exe, model, "-2", "-nt", str(threads), "-o", msh] + method_args
    if size:
        cmd += ["-setnumber", "Mesh.MeshSizeMax", repr(size)]
    t0 = time.time()
    status, log, _ = compare.run_timed(cmd, timeout)
    return status, log, time.time() - t0


def classify_run(status, log, msh):
    """The outcome of a run before its mesh is read: "written" when the mesh is to be read."""
    if status == "timeout":
        return "timeout", ""
    if status.startswith("crash"):
        return "crash", status
    if status != "ok":
        why = first_error(log)
        return ("error" if why else "error (silent)"), why or status
    if not os.path.exists(msh):
        return "unmeshed", "no mesh written"
    return "written", ""


def classify_mesh(stats):
    """The outcome of a written mesh from compare.measure's counts."""
    if stats["unmeshed"]:
        return "unmeshed", "%d surfaces without elements" % stats["unmeshed"]
    if stats["invalid"]:
        return "inverted", "%d elements of SICN <= 0" % stats["invalid"]
    if stats["triangles"]:
        return "triangles", ""
    return "ok", ""


def output_stem(out, label):
    """Where a sweep writing into out puts the files of the CAD file labelled label (add
    ".msh", "-qqs.msh" or ".log")."""
    return os.path.join(out, "meshes", re.sub(r"\W", "_", label))


def mesh_file(label, path, args, work, gmsh):
    """Runs quadflow (and QQS with --qqs) on one file; the row without the mesh measures."""
    model = readable_copy(path, work)
    stem = output_stem(args.out, label)
    size = None
    if args.size:
        read = compare.diagonal(gmsh, model) if gmsh else None
        size = args.size * read[0] if read else None
    row = {"file": label}
    for name, margs, factor in [("", QUADFLOW, 1.)] + ([("qqs_", QQS, QQS_SIZE_FACTOR)]
                                                      if args.qqs else []):
        msh = stem + ("-qqs" if name else "") + ".msh"
        status, log, seconds = run_one(args.gmsh, model, msh, margs,
                                       size * factor if size else None, args.timeout,
                                       args.threads)
        outcome, detail = classify_run(status, log, msh)
        row.update({name + "outcome": outcome, name + "detail": detail,
                    name + "seconds": seconds, name + "msh": msh})
        if not name:
            row["log"] = stem + ".log"
            with open(row["log"], "w") as f:
                f.write(log)
    return row


def measure_row(row, gmsh, prefix=""):
    """Reads the mesh a run wrote (in the main thread) and completes its outcome."""
    msh = row.pop(prefix + "msh")
    if row[prefix + "outcome"] != "written":
        return
    try:
        stats, _ = compare.measure(gmsh, msh)
    except Exception as e:  # a mesh Gmsh cannot read back
        row[prefix + "outcome"], row[prefix + "detail"] = "unmeshed", "unreadable mesh: %s" % e
        return
    row[prefix + "outcome"], row[prefix + "detail"] = classify_mesh(stats)
    for k in ("quads", "triangles", "invalid", "unmeshed", "sicn_min"):
        row[prefix + k] = stats[k]


def sweep(files, args, gmsh):
    """Every file meshed (args.jobs at a time) and measured; the rows in the files' order."""
    work = os.path.join(args.out, "meshes")
    os.makedirs(work, exist_ok=True)
    done = [0]

    def one(item):
        row = mesh_file(item[0], item[1], args, work, gmsh if args.size else None)
        done[0] += 1
        print("[%d/%d] %-50s %-10s %6.1f s%s" % (
            done[0], len(files), item[0], row["outcome"], row["seconds"],
            "   QQS %s %.1f s" % (row["qqs_outcome"], row["qqs_seconds"]) if args.qqs else ""),
            flush=True)
        return row

    if args.size:  # the diagonal is read with the gmsh module: not from several threads
        rows = [one(f) for f in files]
    else:
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            rows = list(pool.map(one, files))
    for row in rows:
        measure_row(row, gmsh)
        if args.qqs:
            measure_row(row, gmsh, "qqs_")
    return rows


def fmt(value, spec="%s"):
    if value == "" or value is None:
        return ""
    return spec % value


def table(rows, qqs):
    head = "| file | outcome | s | quads | triangles | min SICN | detail |"
    rule = "|---|---|---|---|---|---|---|"
    if qqs:
        head += " QQS (11) | QQS s | QQS quads | time / QQS |"
        rule += "---|---|---|---|"
    lines = [head, rule]
    for r in rows:
        line = "| %s | %s | %.1f | %s | %s | %s | %s |" % (
            r["file"], r["outcome"], r["seconds"], fmt(r.get("quads")),
            fmt(r.get("triangles")), fmt(r.get("sicn_min"), "%.3f"), r["detail"])
        if qqs:
            ratio = r["seconds"] / r["qqs_seconds"] if r["qqs_outcome"] in (
                "ok", "triangles", "inverted") and r["qqs_seconds"] > 0 else None
            line += " %s | %.1f | %s | %s |" % (r["qqs_outcome"], r["qqs_seconds"],
                                                 fmt(r.get("qqs_quads")), fmt(ratio, "%.2f"))
        lines.append(line)
    return "\n".join(lines)


def counts(rows, prefix=""):
    n = {}
    for r in rows:
        n[r[prefix + "outcome"]] = n.get(r[prefix + "outcome"], 0) + 1
    return ", ".join("%d %s" % (n[o], o) for o in OUTCOMES if o in n)


def write(rows, args):
    keys = ["file", "outcome", "seconds", "quads", "triangles", "invalid", "unmeshed",
            "sicn_min", "detail"]
    if args.qqs:
        keys += ["qqs_" + k for k in keys[1:]]
    with open(os.path.join(args.out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.2f" % r[k] if isinstance(r.get(k), float) else r.get(k, ""))
                        for k in keys})
    md = table(rows, args.qqs)
    summary = "quadflow: " + counts(rows)
    if args.qqs:
        summary += "; QQS (11): " + counts(rows, "qqs_")
    with open(os.path.join(args.out, "sweep.md"), "w") as f:
        f.write(md + "\n\n" + summary + "\n")
    print(md)
    print(summary)


def parse(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"),
                    help="the build whose gmsh-build/gmsh and gmsh.py are used")
    ap.add_argument("--gmsh", default="", help="the gmsh executable (default: the build's)")
    ap.add_argument("--timeout", type=float, default=300., help="seconds per run")
    ap.add_argument("--jobs", type=int, default=2, help="files meshed at the same time")
    ap.add_argument("--threads", type=int, default=1, help="gmsh -nt of every run")
    ap.add_argument("--size", type=float, default=0.,
                    help="Mesh.MeshSizeMax as a fraction of the diagonal (0: Gmsh's sizes)")
    ap.add_argument("--qqs", action="store_true", help="quasi-structured quad (11) too")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "sweep"))
    ap.add_argument("paths", nargs="+")
    args = ap.parse_args(argv)
    if not args.gmsh:
        args.gmsh = os.path.join(args.build, "gmsh-build", "gmsh")
    return args


def gmsh_module(args):
    """gmsh.py of the build (or next to --gmsh), to read the meshes back."""
    pydir = os.path.dirname(os.path.abspath(args.gmsh))
    sys.path.insert(0, pydir)
    os.environ["LD_LIBRARY_PATH"] = os.pathsep.join(
        [pydir] + [p for p in os.environ.get("LD_LIBRARY_PATH", "").split(os.pathsep) if p])
    import gmsh
    return gmsh


def main():
    args = parse()
    os.makedirs(args.out, exist_ok=True)
    files = cad_files(args.paths)
    if not files:
        sys.exit("sweep.py: no CAD file under %s" % " ".join(args.paths))
    rows = sweep(files, args, gmsh_module(args))
    write(rows, args)


if __name__ == "__main__":
    main()
