"""gmsh MODEL -2 -algo quadflow -o out.msh on one real CAD model: the run succeeds, prints
quadflow's summary, and its mesh has every surface meshed and every element valid.

usage: test_cli_model.py MODEL (relative to the Gmsh source's benchmarks/ folder)
"""
import os
import sys

import qftest
from qftest import check

model = os.path.join(qftest.BENCHMARKS, sys.argv[1])
name = os.path.basename(sys.argv[1]).split(".")[0]
out = os.path.join(qftest.OUT, name + ".msh")
if os.path.exists(out):
    os.remove(out)

rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-o", out])
print("\n".join(l for l in log.splitlines() if "Quadflow" in l or "Error" in l))
check(rc == 0, "%s: gmsh exits with 0 (got %d)" % (name, rc))
check(os.path.exists(out), "%s: the mesh file is written" % name)
n = qftest.count_cad_surfaces(model)
check(qftest.summary_surfaces(log) == n,
      "%s: quadflow's summary counts the model's %d surfaces" % (name, n))
check("Quadflow: time:" in log and "SICN min" in log, "%s: the summary has times and SICN" % name)
if os.path.exists(out):
    row = qftest.check_mesh_file(out, n, name)
    qftest.record("cli " + name, row)
qftest.finish()
