"""The parity pass: with Mesh.QuadflowParity = 1 every surface of a real model has an even
boundary when it is meshed; with 0 some do not. In a mesh of triangles and quads,
4 Q + 3 T = 2 E_interior + B, so a surface's boundary is even exactly when its number of
triangles is."""
import os
import re

import qftest
from qftest import check, gmsh

model = os.path.join(qftest.BENCHMARKS, "step", "mambo_s34.step")


def odd_surfaces(parity):
    out = os.path.join(qftest.OUT, "parity%d.msh" % parity)
    rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-setnumber",
                               "Mesh.QuadflowParity", str(parity), "-o", out])
    check(rc == 0, "parity %d: gmsh exits with 0 (got %d)" % (parity, rc))
    line = [l for l in log.splitlines() if "Quadflow: parity" in l]
    print(line[0] if line else "no parity line")
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(out)
    stats = qftest.surface_stats()
    gmsh.finalize()
    return [s["tag"] for s in stats if s["triangles"] % 2], line


odd, line = odd_surfaces(1)
check(not odd, "parity on: every surface has an even boundary (odd: %s)" % odd)
m = re.search(r"(\d+) of (\d+) surfaces odd, (\d+) curves flipped .*, (\d+) odd after", line[0]
              if line else "")
check(m is not None and int(m.group(1)) > 0 and int(m.group(3)) > 0 and int(m.group(4)) == 0,
      "parity on: the log reports odd surfaces before, flips, and none odd after")
odd, line = odd_surfaces(0)
check(len(odd) > 0, "parity off: some surfaces keep an odd boundary (%d)" % len(odd))

# Meshing 2D on an existing 1D mesh runs the pass too; a curve it does not flip keeps its
# 1D mesh node for node, a flipped one gains or loses exactly one segment.
gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
gmsh.logger.start()
gmsh.open(model)
gmsh.option.setNumber("Mesh.Algorithm", 13)
gmsh.model.mesh.generate(1)


def curve_meshes():
    meshes = {}
    for _, c in gmsh.model.getEntities(1):
        _, coords, _ = gmsh.model.mesh.getNodes(1, c, includeBoundary=True)
        _, elements, _ = gmsh.model.mesh.getElements(1, c)
        meshes[c] = (sum(len(e) for e in elements), [round(x, 12) for x in coords])
    return meshes


before = curve_meshes()
gmsh.model.mesh.generate(2)
after = curve_meshes()
log = gmsh.logger.get()
gmsh.finalize()
m = [re.search(r"(\d+) curves flipped", l) for l in log if "Quadflow: parity" in l]
flips = int(m[-1].group(1)) if m and m[-1] else -1
changed = [c for c in before if before[c] != after[c]]
check(flips > 0, "2D on an existing 1D mesh: the pass runs and flips %d curves" % flips)
check(len(changed) >= flips and all(abs(before[c][0] - after[c][0]) == 1 for c in changed),
      "2D on an existing 1D mesh: %d curves changed, each by one segment; the %d others are "
      "untouched node for node" % (len(changed), len(before) - len(changed)))
qftest.finish()
