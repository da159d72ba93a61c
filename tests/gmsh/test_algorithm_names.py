"""Mesh.Algorithm by name (issue #8): through the API (setString, getNumber, getString), the
command line (-setstring), .geo files (Mesh.Algorithm = "quadflow";), with every 2D name of
-algo giving the same number as -algo does; an unknown name is an error listing the valid
names; numbers and per-surface numbers keep working."""
import os
import re

import qftest
from qftest import check, gmsh

printer = os.path.join(qftest.OUT, "print_algorithm.geo")
with open(printer, "w") as f:
    f.write('Printf("algorithm=%g", Mesh.Algorithm);\n')


def algorithm_after(args):
    rc, log = qftest.run_gmsh(args + [printer, "-0"])
    m = re.findall(r"algorithm=(\d+)", log)
    return rc, (int(m[-1]) if m else None), log


# every 2D name of -algo, as -algo spells it
names = ["MeshAdapt", "meshadapt", "iso", "auto", "Delaunay2D", "del2d", "tri",
         "FrontalDelaunay2D", "front2d", "frontal", "bamg", "DelaunayFrontalForQuads", "delquad",
         "PackingOfParallelograms", "pack", "QuadQuasiStructured", "quadqs", "initial2d",
         "QuadFlow", "quadflow"]
for name in names:
    _, by_algo, _ = algorithm_after(["-algo", name])
    rc, by_string, log = algorithm_after(["-setstring", "Mesh.Algorithm", name])
    check(by_algo is not None and by_algo == by_string and rc == 0,
          "-setstring Mesh.Algorithm %s gives %s, as -algo %s gives %s" % (name, by_string, name,
                                                                        by_algo))

rc, value, log = algorithm_after(["-setstring", "Mesh.Algorithm", "quadflow"])
check(value == 13, "-setstring Mesh.Algorithm quadflow sets 13")
rc, value, log = algorithm_after(["-setstring", "Mesh.Algorithm", "13"])
check(value == 13, "-setstring Mesh.Algorithm 13 (a number as a string) sets 13")
rc, value, log = algorithm_after(["-setnumber", "Mesh.Algorithm", "13"])
check(value == 13, "-setnumber Mesh.Algorithm 13 still works")

# .geo
geo = os.path.join(qftest.OUT, "by_name.geo")
with open(geo, "w") as f:
    f.write('SetFactory("OpenCASCADE");\nBox(1) = {0, 0, 0, 1, 1, 1};\n'
            'Mesh.MeshSizeMax = 0.25;\nMesh.Algorithm = "quadflow";\n')
rc, log = qftest.run_gmsh([geo, "-2", "-o", os.path.join(qftest.OUT, "by_name.msh")])
check(rc == 0 and qftest.summary_surfaces(log) == 6,
      '.geo Mesh.Algorithm = "quadflow": quadflow meshes the 6 faces of a box (rc %d)' % rc)

# unknown names
rc, value, log = algorithm_after(["-setstring", "Mesh.Algorithm", "quadflw"])
check(rc != 0 and "Unknown 2D mesh algorithm 'quadflw'" in log and "quadflow" in log
      and "front2d" in log, "an unknown name is an error listing the valid names")
bad = os.path.join(qftest.OUT, "bad_name.geo")
with open(bad, "w") as f:
    f.write('Mesh.Algorithm = "nonsense";\n')
rc, log = qftest.run_gmsh([bad, "-0"])
check(rc != 0 and "Unknown 2D mesh algorithm 'nonsense'" in log,
      ".geo: an unknown name is an error (rc %d)" % rc)

# the API
gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setString("Mesh.Algorithm", "quadflow")
check(gmsh.option.getNumber("Mesh.Algorithm") == 13,
      "API: setString('Mesh.Algorithm', 'quadflow') then getNumber gives 13")
check(gmsh.option.getString("Mesh.Algorithm") == "quadflow",
      "API: getString('Mesh.Algorithm') gives the name")
gmsh.option.setNumber("Mesh.Algorithm", 6)
check(gmsh.option.getString("Mesh.Algorithm") == "front2d",
      "API: after setNumber 6, getString gives front2d")
try:
    gmsh.option.setString("Mesh.Algorithm", "bogus")
    raised = ""
except Exception as e:
    raised = str(e)
check("Unknown 2D mesh algorithm 'bogus'" in raised and "quadflow" in raised,
      "API: an unknown name raises an error listing the valid names (%s)" % raised[:60])
check(gmsh.option.getNumber("Mesh.Algorithm") == 6, "API: an unknown name changes nothing")

# per surface, by number, with the global algorithm set by name
gmsh.open(os.path.join(qftest.BENCHMARKS, "step", "mambo_s34.step"))
gmsh.option.setString("Mesh.Algorithm", "front2d")
tags = [t for _, t in gmsh.model.getEntities(2)][:2]
for t in tags:
    gmsh.model.mesh.setAlgorithm(2, t, 13)
gmsh.logger.start()
gmsh.model.mesh.generate(2)
log = "\n".join(gmsh.logger.get())
gmsh.finalize()
check(qftest.summary_surfaces(log) == 2, "API: setAlgorithm(2, tag, 13) on 2 surfaces still works")
qftest.finish()
