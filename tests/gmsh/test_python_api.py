"""quadflow through the Python API: Mesh.Algorithm = 13 for the whole model, and
gmsh.model.mesh.setAlgorithm(2, tag, 13) for chosen surfaces only."""
import os
import re
import subprocess
import sys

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

# 3. the logger at verbosity 99 around a recombination (patch 0017): recombineIntoQuads prints
# from inside an unnamed OpenMP critical section, the logger stored each message inside one
# too, and the thread waited for itself. In a child process, with a time limit.
LOGGED_RECOMBINATION = '''
import sys
sys.path.insert(0, sys.argv[1])
import gmsh
gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setNumber("General.Verbosity", 99)
gmsh.model.occ.addRectangle(0, 0, 0, 1, 1)
gmsh.model.occ.synchronize()
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.1)
gmsh.option.setNumber("Mesh.Algorithm", int(sys.argv[2]))
gmsh.option.setNumber("Mesh.RecombineAll", 1)
gmsh.logger.start()
gmsh.model.mesh.generate(2)
log = gmsh.logger.get()
print("quads", len(gmsh.model.mesh.getElementsByType(3)[0]),
      "topological", sum("Topological optimization" in line for line in log))
gmsh.finalize()
'''
for algorithm in (6, 13):
    try:
        child = subprocess.run([sys.executable, "-c", LOGGED_RECOMBINATION, os.environ["GMSH_PYDIR"],
                                str(algorithm)], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, timeout=60,
                               cwd=qftest.OUT)
        out, code = child.stdout, child.returncode
    except subprocess.TimeoutExpired:
        out, code = "did not end within 60 s", None
    found = re.search(r"quads (\d+) topological (\d+)", out)
    check(code == 0 and found is not None and int(found.group(1)) > 0,
          "API logger at verbosity 99, algorithm %d with Mesh.RecombineAll: meshed (%s)"
          % (algorithm, out.strip().splitlines()[-1] if out.strip() else code))
    if algorithm == 6:
        check(found is not None and int(found.group(2)) > 0,
              "API logger: the topological passes' messages are in the log (%s)"
              % (found.group(0) if found else "-"))
qftest.finish()
