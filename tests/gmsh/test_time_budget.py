"""Mesh.QuadflowTimeBudget: with a budget already spent when each surface starts, every surface
still ends meshed and valid (the first method that gives a valid mesh is kept, the finish and
the smoother stop at once), each such surface is named in a warning, gmsh exits with 0; with
the default budget no surface of the same model runs out of time. A negative budget is refused.

usage: test_time_budget.py MODEL (relative to the Gmsh source's benchmarks/ folder)
"""
import os
import re
import sys

import qftest
from qftest import check

model = os.path.join(qftest.BENCHMARKS, sys.argv[1])
name = os.path.basename(sys.argv[1]).split(".")[0]
n = qftest.count_cad_surfaces(model)

out = os.path.join(qftest.OUT, name + "-budget.msh")
rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-setnumber",
                           "Mesh.QuadflowTimeBudget", "1e-9", "-o", out])
spent = set(int(t) for t in re.findall(r"Quadflow: surface (\d+): time budget", log))
print("surfaces out of time: %s" % sorted(spent))
check(rc == 0, "%s, budget 1e-9 s: gmsh exits with 0 (got %d)" % (name, rc))
check(len(spent) == n, "%s, budget 1e-9 s: a warning names each of the %d surfaces (%d named)"
      % (name, n, len(spent)))
check("no further method tried" in log,
      "%s, budget 1e-9 s: a surface that fell back stopped after its first valid mesh" % name)
if os.path.exists(out):
    qftest.check_mesh_file(out, n, name + " (budget 1e-9 s)")
else:
    check(False, "%s, budget 1e-9 s: the mesh file is written" % name)

out = os.path.join(qftest.OUT, name + "-default-budget.msh")
rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-o", out])
check(rc == 0, "%s, default budget: gmsh exits with 0 (got %d)" % (name, rc))
check("time budget" not in log, "%s, default budget: no surface runs out of time" % name)

rc, log = qftest.run_gmsh([model, "-0", "-setnumber", "Mesh.QuadflowTimeBudget", "-1", "-o",
                           os.path.join(qftest.OUT, name + "-budget.geo_unrolled")])
check("Mesh.QuadflowTimeBudget must be >= 0" in log, "a negative budget is refused with an error")
qftest.finish()
