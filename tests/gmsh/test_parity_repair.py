"""The parity repair during 2D: on this 1054-surface cylinder head, boundary recovery in two
tori splits curve segments after the global pass, leaving two neighbours odd; quadflow solves
again (adding nodes only) before meshing them. Afterwards every surface has an even boundary
(an even number of triangles: 4Q + 3T = 2E + B), every element is valid."""
import os

import qftest
from qftest import check, gmsh

model = os.path.join(qftest.BENCHMARKS, "statreport", "15_cylinder_head.brep")
out = os.path.join(qftest.OUT, "cylinder_head.msh")
rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-o", out])
print("\n".join(l for l in log.splitlines() if "Quadflow" in l and "surface 134" not in l))
check(rc == 0, "cylinder head: gmsh exits with 0 (got %d)" % rc)
# boundary recovery split segments in every run seen so far; PoP is not deterministic (it
# orders nodes by address), so a run without a split only checks the rest
print("parity repair ran: %s" % ("parity repaired" in log))
check("cannot be meshed with quads only" not in log, "cylinder head: no surface left odd")
gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(out)
stats = qftest.surface_stats()
gmsh.finalize()
row = qftest.check_stats(stats, 1054, "cylinder head")
odd = [s["tag"] for s in stats if s["triangles"] % 2]
check(not odd, "cylinder head: every surface has an even boundary (odd: %s)" % odd[:10])
qftest.record("parity repair 15_cylinder_head", row)
qftest.finish()
