"""A .geo file with `MeshAlgorithm Surface{...} = 13;`: only those surfaces go to quadflow.
Also Mesh.Algorithm = 13 set in a .geo file and with -setnumber, for the whole model."""
import os

import qftest
from qftest import check, gmsh

here = os.path.dirname(os.path.abspath(__file__))
geo = os.path.join(here, "per_surface.geo")
chosen = [1, 2, 7]

out = os.path.join(qftest.OUT, "per_surface.msh")
rc, log = qftest.run_gmsh([geo, "-2", "-o", out])
check(rc == 0, ".geo per surface: gmsh exits with 0 (got %d)" % rc)
check(qftest.summary_surfaces(log) == len(chosen),
      ".geo per surface: quadflow's summary counts surfaces %s (got %s)"
      % (chosen, qftest.summary_surfaces(log)))
gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(out)
stats = qftest.surface_stats()
gmsh.finalize()
qftest.check_stats(stats, 9, ".geo per surface")
for s in stats:
    if s["tag"] in chosen:
        check(s["quads"] > 0, ".geo per surface: surface %d (quadflow) has quads" % s["tag"])
    else:
        check(s["quads"] == 0, ".geo per surface: surface %d (Frontal) has no quad" % s["tag"])

# the global option, from a .geo file and from the command line
whole = os.path.join(qftest.OUT, "whole.geo")
with open(whole, "w") as f:
    f.write('SetFactory("OpenCASCADE");\nBox(1) = {0, 0, 0, 1, 1, 1};\n'
            'Mesh.MeshSizeMax = 0.2;\nMesh.Algorithm = 13;\n')
rc, log = qftest.run_gmsh([whole, "-2", "-o", os.path.join(qftest.OUT, "whole.msh")])
check(rc == 0 and qftest.summary_surfaces(log) == 6,
      ".geo Mesh.Algorithm = 13: quadflow meshes the 6 faces of a box (rc %d, %s)"
      % (rc, qftest.summary_surfaces(log)))
with open(whole, "w") as f:
    f.write('SetFactory("OpenCASCADE");\nBox(1) = {0, 0, 0, 1, 1, 1};\n'
            'Mesh.MeshSizeMax = 0.2;\n')
rc, log = qftest.run_gmsh([whole, "-2", "-setnumber", "Mesh.Algorithm", "13",
                           "-o", os.path.join(qftest.OUT, "whole.msh")])
check(rc == 0 and qftest.summary_surfaces(log) == 6,
      "-setnumber Mesh.Algorithm 13: quadflow meshes the 6 faces (rc %d, %s)"
      % (rc, qftest.summary_surfaces(log)))
rc, log = qftest.run_gmsh([whole, "-2", "-algo", "QuadFlow",
                           "-o", os.path.join(qftest.OUT, "whole.msh")])
check(rc == 0 and qftest.summary_surfaces(log) == 6,
      "-algo QuadFlow: quadflow meshes the 6 faces (rc %d, %s)"
      % (rc, qftest.summary_surfaces(log)))
rc, log = qftest.run_gmsh([whole, "-2", "-o", os.path.join(qftest.OUT, "whole.msh")])
check(rc == 0 and qftest.summary_surfaces(log) is None and "Quadflow" not in log,
      "without quadflow selected, quadflow stays silent (rc %d)" % rc)
qftest.finish()
