"""The parity repair during 2D. On this crankshaft (statreport/Kurbelwelle.stp, 58 surfaces,
half a second), boundary recovery splits a curve segment of surface 23 after the global pass,
leaving it with an odd boundary (7 segments); the surface waits, quadflow solves the parity
problem again between Mesh2D's passes (adding nodes only: a curve split) and meshes it again.
The test asserts that this happened, from the log, and that afterwards every surface has an
even boundary and is all-quad (an even number of triangles: 4Q + 3T = 2E + B), every element
valid. With the repair off the surface would keep a triangle."""
import os
import re

import qftest
from qftest import check, gmsh

model = os.path.join(qftest.BENCHMARKS, "statreport", "Kurbelwelle.stp")
out = os.path.join(qftest.OUT, "kurbelwelle.msh")
rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-o", out])
print("\n".join(l for l in log.splitlines() if "Quadflow" in l))
check(rc == 0, "crankshaft: gmsh exits with 0 (got %d)" % rc)
odd = re.findall(r"Quadflow: surface (\d+) had an odd boundary \((\d+) segments\) after "
                 r"boundary recovery", log)
check(len(odd) > 0, "crankshaft: some surface had an odd boundary after boundary recovery")
repairs = re.findall(r"Quadflow: parity repaired: (\d+) curves split, (\d+) surfaces meshed "
                     r"again", log)
check(any(int(split) > 0 for split, _ in repairs),
      "crankshaft: the parity repair split a curve (%s)" % repairs)
check("cannot be meshed with quads only" not in log, "crankshaft: no surface left odd")
gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(out)
stats = qftest.surface_stats()
gmsh.finalize()
row = qftest.check_stats(stats, 58, "crankshaft")
check(row["triangles"] == 0, "crankshaft: all-quad (%d triangles)" % row["triangles"])
odd_tags = {int(tag) for tag, _ in odd}
repaired = [s for s in stats if s["tag"] in odd_tags]
check(repaired and all(s["triangles"] == 0 for s in repaired),
      "crankshaft: the surfaces that were odd are all-quad (%s)"
      % [(s["tag"], s["triangles"]) for s in repaired])
qftest.record("parity repair Kurbelwelle", row)
qftest.finish()
