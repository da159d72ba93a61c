"""Mesh.QuadflowTimeBudget and Mesh.QuadflowModelTimeBudget.

- A surface budget already spent when each surface starts: every surface still ends meshed and
  valid (the first method that gives a valid mesh is kept, the finish and the smoother stop at
  once), each such surface is named in a warning, gmsh exits with 0.
- A model budget already spent when the surfaces start: the same meshes' kind (every surface
  meshed and valid), but one warning for the model that names every surface, none per
  surface, and cavity remeshing skipped on the surfaces it would have tried.
- With the default budgets no surface and no model of the same file runs out of time.
- A negative budget of either kind is refused.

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


def mesh_spent(option, suffix):
    """Meshes the model with option set to 1e-9 s; the log. Checks exit code and mesh file."""
    out = os.path.join(qftest.OUT, "%s-%s.msh" % (name, suffix))
    rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-setnumber", option, "1e-9",
                               "-o", out])
    check(rc == 0, "%s, %s 1e-9 s: gmsh exits with 0 (got %d)" % (name, option, rc))
    if os.path.exists(out):
        qftest.check_mesh_file(out, n, "%s (%s 1e-9 s)" % (name, option))
    else:
        check(False, "%s, %s 1e-9 s: the mesh file is written" % (name, option))
    return log


def surfaces_named_per_surface(log):
    return set(int(t) for t in re.findall(r"Quadflow: surface (\d+): time budget", log))


def tag_ranges(text):
    """The tags of describe_tag_ranges' text ("1-8, 12, 14-15")."""
    tags = set()
    for part in text.split(", "):
        first, _, last = part.partition("-")
        tags.update(range(int(first), int(last or first) + 1))
    return tags


log = mesh_spent("Mesh.QuadflowTimeBudget", "budget")
spent = surfaces_named_per_surface(log)
print("surfaces out of time: %s" % sorted(spent))
check(len(spent) == n, "%s, surface budget 1e-9 s: a warning names each of the %d surfaces "
      "(%d named)" % (name, n, len(spent)))
check("no further method tried" in log,
      "%s, surface budget 1e-9 s: a surface that fell back stopped after its first valid mesh"
      % name)

log = mesh_spent("Mesh.QuadflowModelTimeBudget", "model-budget")
warnings = re.findall(r"model's time budget \(Mesh.QuadflowModelTimeBudget 1e-09 s\) ran out "
                      r"after [^:]*: (\d+) surfaces cut short[^(]*\(([-0-9, ]+)\)"
                      r"(?:; (\d+) surfaces left out of cavity remeshing \(([-0-9, ]+)\))?",
                      log)
print("model budget warnings: %s" % warnings)
check(len(warnings) == 1, "%s, model budget 1e-9 s: one warning for the model (got %d)"
      % (name, len(warnings)))
if warnings:
    cut, tags, skipped, skipped_tags = warnings[0]
    check(int(cut) == n and tag_ranges(tags) == set(range(1, n + 1)),
          "%s, model budget 1e-9 s: the warning names all %d surfaces (%s: %s)"
          % (name, n, cut, tags))
    check(skipped and int(skipped) > 0 and len(tag_ranges(skipped_tags)) == int(skipped),
          "%s, model budget 1e-9 s: cavity remeshing skipped on the surfaces it would try (%s)"
          % (name, skipped or "none"))
check(not surfaces_named_per_surface(log),
      "%s, model budget 1e-9 s: no per-surface budget warning" % name)
check("cavity remeshing:" not in log,
      "%s, model budget 1e-9 s: no surface went through cavity remeshing" % name)

out = os.path.join(qftest.OUT, name + "-default-budget.msh")
rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-o", out])
check(rc == 0, "%s, default budgets: gmsh exits with 0 (got %d)" % (name, rc))
check("time budget" not in log, "%s, default budgets: no surface or model runs out of time"
      % name)
check("cavity remeshing:" in log, "%s, default budgets: cavity remeshing ran" % name)

for option in ("Mesh.QuadflowTimeBudget", "Mesh.QuadflowModelTimeBudget"):
    rc, log = qftest.run_gmsh([model, "-0", "-setnumber", option, "-1", "-o",
                               os.path.join(qftest.OUT, name + "-budget.geo_unrolled")])
    check(option + " must be >= 0" in log, "a negative %s is refused with an error" % option)
qftest.finish()
