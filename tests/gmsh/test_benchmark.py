"""benchmarks/compare.py, the side-by-side benchmark, on two small models of the Gmsh
benchmarks plus a missing and a corrupt file: every method runs, every row of the CSV and the
Markdown table says what the issue asks for (QQS's statistics names, counts that match the
model, quadflow's stages, flips and faces by method), the summary has a line per method and a
ratio per other method, the failures are listed, and the three plots are PNG files. A second
run with a time limit shorter than any mesh gives "timeout" rows, not a hang or a traceback.

usage: test_benchmark.py MODEL [MODEL ...] (relative to the Gmsh source's benchmarks/ folder)
"""
import csv
import math
import os
import shutil
import subprocess
import sys

import qftest
from qftest import check

HERE = os.path.dirname(os.path.abspath(__file__))
COMPARE = os.path.join(HERE, "..", "..", "benchmarks", "compare.py")
# compare.py takes a build folder and runs <build>/gmsh-build/gmsh
BUILD = os.path.dirname(os.path.abspath(os.environ["GMSH_PYDIR"]))
METHODS = ["quadflow", "QQS (11)", "PoP + Blossom (9)", "Frontal + Blossom + subdiv. (6)"]


def compare(out, args, timeout=900):
    if os.path.isdir(out):
        shutil.rmtree(out)
    p = subprocess.run([sys.executable, COMPARE, "--build", BUILD, "--out", out] + args,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       errors="replace", timeout=timeout, stdin=subprocess.DEVNULL)
    print(p.stdout[-3000:])
    return p.returncode, p.stdout


def read_csv(out):
    with open(os.path.join(out, "benchmark.csv"), newline="") as f:
        return list(csv.DictReader(f))


def counts(path):
    qftest.gmsh.initialize(readConfigFiles=False)
    qftest.gmsh.option.setNumber("General.Terminal", 0)
    qftest.gmsh.open(path)
    n = (len(qftest.gmsh.model.getEntities(2)), len(qftest.gmsh.model.getEntities(1)))
    qftest.gmsh.finalize()
    return n


def diagonal(path):
    qftest.gmsh.initialize(readConfigFiles=False)
    qftest.gmsh.option.setNumber("General.Terminal", 0)
    d = qftest.diagonal(path)
    qftest.gmsh.finalize()
    return d


models = [os.path.join(qftest.BENCHMARKS, m) for m in sys.argv[1:]]
names = [os.path.basename(m).split(".")[0] for m in models]
work = os.path.join(qftest.OUT, "benchmark")
os.makedirs(work, exist_ok=True)
corrupt = os.path.join(work, "corrupt_input.step")
with open(corrupt, "w") as f:
    f.write("ISO-10303-21;\nHEADER;\nthis is not a STEP file\n")
missing = os.path.join(work, "missing_input.step")

out = os.path.join(work, "all-methods")
rc, log = compare(out, ["--size", "0.05", "--timeout", "300"] + models + [corrupt, missing])
check(rc == 0, "compare.py exits with 0 (got %d)" % rc)
check("Traceback" not in log, "compare.py prints no traceback")
rows = read_csv(out) if os.path.exists(os.path.join(out, "benchmark.csv")) else []
check(len(rows) == 4 * (len(models) + 2),
      "benchmark.csv: a row per model and method (%d rows)" % len(rows))
header = set(rows[0].keys()) if rows else set()
for key in ["model", "surfaces", "curves", "method", "status", "seconds", "peak_mb", "n_quads",
            "n_triangles", "n_invalid", "SICN_min", "SICN_avg", "SICN_med", "SICN_p5",
            "SICN_bound", "polished_nodes", "n_irregular", "n_val3", "n_val5", "n_val_other",
            "parity_flips",
            "faces_by_method", "faces_pattern", "t_mesh_1D", "t_mesh_2D", "t_guiding_field",
            "t_parity", "t_surfaces", "t_finish"]:
    check(key in header, "benchmark.csv has the column " + key)
by = {(r["model"], r["method"]): r for r in rows}

for model, name in zip(models, names):
    nsurf, ncurv = counts(model)
    for method in METHODS:
        r = by.get((name, method))
        if r is None:
            check(False, "%s, %s: a row" % (name, method))
            continue
        what = "%s, %s" % (name, method)
        check(r["status"] == "ok", "%s: status ok (%s)" % (what, r["status"]))
        check(r["surfaces"] == str(nsurf) and r["curves"] == str(ncurv),
              "%s: %s surfaces and %s curves, the model has %d and %d"
              % (what, r["surfaces"], r["curves"], nsurf, ncurv))
        check(int(r["n_quads"] or 0) > 0, "%s: %s quads" % (what, r["n_quads"]))
        check(float(r["peak_mb"] or 0) > 10, "%s: peak memory %s MB" % (what, r["peak_mb"]))
        check(float(r["seconds"]) > 0 and float(r["t_mesh_2D"] or -1) >= 0,
              "%s: total and 2D time (%s s, %s s)" % (what, r["seconds"], r["t_mesh_2D"]))
        irr = int(r["n_irregular"] or -1)
        check(irr == int(r["n_val3"]) + int(r["n_val5"]) + int(r["n_val_other"]),
              "%s: irregular vertices %s = valence 3 + 5 + other" % (what, r["n_irregular"]))
        lo, mean = float(r["SICN_min"] or "nan"), float(r["SICN_avg"] or "nan")
        check(-1 <= lo <= float(r["SICN_p5"]) <= float(r["SICN_med"]) <= 1 and lo <= mean,
              "%s: SICN min %s <= 5%% %s <= median %s" % (what, r["SICN_min"], r["SICN_p5"],
                                                         r["SICN_med"]))
        # the boundary's bound is an upper bound for every all-quad mesh of that boundary
        if r["n_triangles"] == "0":
            check(lo <= float(r["SICN_bound"] or "nan") + 1e-9,
                  "%s: min SICN %s <= the bound of its boundary %s"
                  % (what, r["SICN_min"], r["SICN_bound"]))
    q = by.get((name, "quadflow"), {})
    check(q.get("n_triangles") == "0" and q.get("n_invalid") == "0" and
          float(q.get("SICN_min") or 0) > 0.3,
          "%s, quadflow: all-quad, valid, min SICN %s > 0.3" % (name, q.get("SICN_min")))
    check(q.get("parity_flips", "") != "" and q.get("faces_by_method", "") != "" and
          q.get("t_surfaces", "") != "" and q.get("t_guiding_field", "") != "",
          "%s, quadflow: flips (%s), faces by method (%s) and stage times from its log"
          % (name, q.get("parity_flips"), q.get("faces_by_method")))
    # irregular vertices stage by stage, from the log: the last stage's count is the written
    # mesh's (neither model has a surface that the dispatcher does not mesh)
    staged = [q.get(k, "") for k in ("irregular_made", "irregular_finished",
                                      "irregular_remeshed")]
    check("" not in staged and staged[2] == q.get("n_irregular"),
          "%s, quadflow: irregular vertices made, finished, remeshed %s; the last is the mesh's "
          "(%s)" % (name, staged, q.get("n_irregular")))
    check(by.get((name, "PoP + Blossom (9)"), {}).get("parity_flips") == "",
          "%s: quadflow's columns stay empty for the other methods" % name)

for bad in ["corrupt_input", "missing_input"]:
    check(all(by.get((bad, m), {}).get("status") == "unreadable" for m in METHODS),
          "%s: every method's row says unreadable" % bad)

md = open(os.path.join(out, "benchmark.md")).read() if rows else ""
check("quadflow by stage, interior irregular vertices" in log,
      "the summary has a line on irregular vertices stage by stage")
for method in METHODS:
    check(("\n| %s | %d |" % (method, len(models) + 2)) in md,
          "benchmark.md: a summary line for %s over %d models" % (method, len(models) + 2))
    if method != "quadflow":
        check(("quadflow / %s: time ratio median" % method) in md and "summed times" in md,
              "benchmark.md: the time and quality ratios of quadflow / %s" % method)
    check(("%s: min SICN below 0.3 on " % method) in md,
          "benchmark.md: how many %s meshes are below 0.3, against their boundary's bound"
          % method)
check("Failures (crash, timeout, non-zero exit, unmeshed surfaces): " in md and
      "quadflow: corrupt_input unreadable" in md and "quadflow: missing_input unreadable" in md,
      "benchmark.md: the failures name the two unreadable files")
for png in ["sicn_histograms.png", "time_per_model.png", "time_vs_quads.png"]:
    path = os.path.join(out, png)
    ok = os.path.exists(path) and os.path.getsize(path) > 1000
    check(ok and open(path, "rb").read(8) == b"\x89PNG\r\n\x1a\n", "plot %s is a PNG" % png)

# a limit far below the time any of these methods takes on the first model
out = os.path.join(work, "timeout")
rc, log = compare(out, ["--methods", "QQS,PoP", "--timeout", "0.01", models[0]])
check(rc == 0 and "Traceback" not in log, "compare.py with a 0.01 s limit exits with 0")
rows = read_csv(out) if os.path.exists(os.path.join(out, "benchmark.csv")) else []
check([r["method"] for r in rows] == ["QQS (11)", "PoP + Blossom (9)"],
      "--methods QQS,PoP runs those two methods only")
check(rows and all(r["status"] == "timeout" for r in rows),
      "a run over the limit is a timeout row (%s)" % [r["status"] for r in rows])

# --quadflow-set: an option for the quadflow runs only
out = os.path.join(work, "no-polish")
rc, log = compare(out, ["--methods", "quadflow", "--quadflow-set", "Mesh.QuadflowPolish", "0",
                        models[0]])
rows = read_csv(out) if os.path.exists(os.path.join(out, "benchmark.csv")) else []
check(rc == 0 and len(rows) == 1 and rows[0]["polished_nodes"] == "0",
      "--quadflow-set Mesh.QuadflowPolish 0: quadflow's run polished no node (%s)"
      % [r.get("polished_nodes") for r in rows])
# the size --match-quads tries next: by log-log interpolation between runs on either side of
# QQS's count, else from the nearest run (not from the last one tried: a run farther off than
# the best one sent 8ca87f8's matching further the same way)
sys.path.insert(0, os.path.dirname(COMPARE))
from compare import next_match_size  # noqa: E402
check(abs(next_match_size([(1., 400)], 100) - 2.) < 1e-12 and
      abs(next_match_size([(1., 400), (2., 90)], 100) - 2. ** (math.log(4) / math.log(40 / 9)))
      < 1e-12 and
      abs(next_match_size([(4., 120), (1., 400), (8., 60)], 100) -
          4. * 2. ** (math.log(1.2) / math.log(2.))) < 1e-12 and
      abs(next_match_size([(1., 400), (3., 250), (2., 300)], 100) - 3. * 2.5 ** 0.5) < 1e-12,
      "--match-quads: the next size between the runs around the target, else from the nearest")
# --match-quads: quadflow at a quarter of the size would have about 16 times QQS's quads
# (which meshes at twice the size); meshed again until within 20% of them, rows in the usual order
out = os.path.join(work, "match-quads")
rc, log = compare(out, ["--methods", "quadflow,QQS", "--quadflow-size", "0.25",
                        "--match-quads", "0.2", models[0]])
rows = read_csv(out) if os.path.exists(os.path.join(out, "benchmark.csv")) else []
check(rc == 0 and [r["method"] for r in rows] == ["quadflow", "QQS (11)"],
      "--match-quads: exits with 0, a quadflow row then a QQS row (%s)"
      % [r["method"] for r in rows])
if len(rows) == 2:
    ratio = int(rows[0]["n_quads"] or 0) / max(int(rows[1]["n_quads"] or 0), 1)
    check(int(rows[0]["match_runs"] or 0) >= 2 and abs(ratio - 1.) <= 0.2 and
          float(rows[0]["size"]) > 1.5 * 0.25 * 0.02 * diagonal(models[0]),
          "... quadflow meshed again (%s runs) at a larger size (%s) to %.2f times QQS's quads"
          % (rows[0]["match_runs"], rows[0]["size"], ratio))
    check("at quad counts within 20% of QQS's (1 models)" in log,
          "... and the summary's figures at comparable quad counts")
# a method that exits 0 but leaves a mesh file Gmsh cannot read: a row that says so, the run
# goes on (QQS left one on Top.stp that stopped a full run with a traceback)
fake = os.path.join(work, "fake-build")
if os.path.isdir(fake):
    shutil.rmtree(fake)
os.makedirs(os.path.join(fake, "gmsh-build"))
for name in os.listdir(os.path.join(BUILD, "gmsh-build")):
    if name == "gmsh.py" or name.startswith("libgmsh"):
        os.symlink(os.path.join(BUILD, "gmsh-build", name),
                   os.path.join(fake, "gmsh-build", name))
os.symlink(os.path.join(BUILD, "gmsh-4.13.1"), os.path.join(fake, "gmsh-4.13.1"))
with open(os.path.join(fake, "gmsh-build", "gmsh"), "w") as f:
    f.write('#!/bin/sh\n# writes a mesh file that names a node it does not have\n'
            'while [ $# -gt 0 ]; do [ "$1" = "-o" ] && out="$2"; shift; done\n'
            'printf \'$MeshFormat\\n4.1 0 8\\n$EndMeshFormat\\n$Elements\\n1 1 1 1\\n'
            '2 1 3 1\\n1 7 8 9 10\\n$EndElements\\n\' > "$out"\n')
os.chmod(os.path.join(fake, "gmsh-build", "gmsh"), 0o755)
out = os.path.join(work, "bad-output")
if os.path.isdir(out):
    shutil.rmtree(out)
p = subprocess.run([sys.executable, COMPARE, "--build", fake, "--out", out, "--methods",
                    "quadflow", models[0]], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   text=True, errors="replace", timeout=300, stdin=subprocess.DEVNULL)
print(p.stdout[-2000:])
rows = read_csv(out) if os.path.exists(os.path.join(out, "benchmark.csv")) else []
check(p.returncode == 0 and "Traceback" not in p.stdout,
      "an unreadable mesh file: compare.py exits with 0, no traceback")
check(len(rows) == 1 and rows[0]["status"] == "unreadable mesh",
      "its row says unreadable mesh (%s)" % [r.get("status") for r in rows])
qftest.finish()
