"""quadflow through the Python API: Mesh.Algorithm = 13 for the whole model, and
gmsh.model.mesh.setAlgorithm(2, tag, 13) for chosen surfaces only."""
import os

import qftest
from qftest import check, gmsh

model = os.path.join(qftest.BENCHMARKS, "step", "mambo_s34.step")


def run(setup):
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.logger.start()
    gmsh.open(model)
    chosen = setup()
    gmsh.model.mesh.generate(2)
    log = gmsh.logger.get()
    gmsh.logger.stop()
    stats = qftest.surface_stats()
    gmsh.finalize()
    return chosen, log, stats


# 1. the whole model
def whole():
    gmsh.option.setNumber("Mesh.Algorithm", 13)
    value = gmsh.option.getNumber("Mesh.Algorithm")
    check(value == 13, "API: getNumber('Mesh.Algorithm') gives 13 after setNumber (got %g)" % value)
    return [t for _, t in gmsh.model.getEntities(2)]


chosen, log, stats = run(whole)
text = "\n".join(log)
check(qftest.summary_surfaces(text) == len(chosen),
      "API: quadflow meshed all %d surfaces" % len(chosen))
check(not any(l.startswith("Error") for l in log), "API: no error logged")
row = qftest.check_stats(stats, len(chosen), "API mambo_s34")
qftest.record("api mambo_s34", row)
check(row["quad_fraction"] > 0.5, "API: the mesh is mostly quads (%.3f)" % row["quad_fraction"])


# 2. three surfaces only, the others with the default Frontal-Delaunay
def some():
    tags = [t for _, t in gmsh.model.getEntities(2)][:3]
    for t in tags:
        gmsh.model.mesh.setAlgorithm(2, t, 13)
    return tags


chosen, log, stats = run(some)
text = "\n".join(log)
check(qftest.summary_surfaces(text) == 3,
      "API per surface: quadflow's summary counts the 3 chosen surfaces (got %s)"
      % qftest.summary_surfaces(text))
qftest.check_stats(stats, len(stats), "API per surface")
for s in stats:
    if s["tag"] in chosen:
        check(s["quads"] > 0, "API per surface: chosen surface %d has quads" % s["tag"])
    else:
        check(s["quads"] == 0 and s["triangles"] > 0,
              "API per surface: surface %d keeps Frontal-Delaunay triangles" % s["tag"])
qftest.finish()
