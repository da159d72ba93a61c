"""The parity pass on a periodic pair of surfaces: each copy curve keeps exactly its master's
segment count, every surface ends with an even boundary, the copy surface is meshed as a copy
of its master, and all six surfaces are meshed with valid elements.

The same on a periodic pair of tubes whose circles the parity pass ties (qftest's
periodic_twin_bosses: the fillet round a boss's top, a copy of the other boss's): a flip of the
first circle's group remeshes its tied circle, and the copy's circles are made anew from both
(before, the copy of the tied circle kept its count: "Periodic meshing of surface 24 with
surface 23: curve 54 has 12 vertices, whereas correspondant 52 has 11", no mesh)."""
import os

import qftest
from qftest import check, gmsh

here = os.path.dirname(os.path.abspath(__file__))
for parity in (1, 3):
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.logger.start()
    gmsh.open(os.path.join(here, "periodic_box.geo"))
    gmsh.option.setNumber("Mesh.QuadflowParity", parity)
    gmsh.model.mesh.generate(2)
    log = gmsh.logger.get()
    line = [l for l in log if "Quadflow: parity" in l]
    print(line[-1] if line else "no parity line")
    pairs = []
    for _, c in gmsh.model.getEntities(1):
        master = gmsh.model.mesh.getPeriodicNodes(1, c)[0]
        if master != c:
            count = lambda t: sum(len(e) for e in gmsh.model.mesh.getElements(1, t)[1])
            pairs.append((c, master, count(c), count(master)))
    stats = qftest.surface_stats()
    gmsh.finalize()
    label = "periodic box, Mesh.QuadflowParity %d" % parity
    check(len(pairs) == 4, "%s: 4 copy curves (%s)" % (label, pairs))
    check(all(a == b for _, _, a, b in pairs),
          "%s: every copy curve has its master's segment count" % label)
    qftest.check_stats(stats, 6, label)
    odd = [s["tag"] for s in stats if s["triangles"] % 2]
    check(not odd, "%s: every surface has an even boundary (odd: %s)" % (label, odd))
    check(any("as a copy of surface 1" in l for l in log), "%s: surface 2 is a copy" % label)

def copy_curve_counts():
    """(copy curve, master, copy's segments, master's) for every periodic curve of the model."""
    pairs = []
    count = lambda t: sum(len(e) for e in gmsh.model.mesh.getElements(1, t)[1])
    for _, c in gmsh.model.getEntities(1):
        master = gmsh.model.mesh.getPeriodicNodes(1, c)[0]
        if master != c:
            pairs.append((c, master, count(c), count(master)))
    return pairs


gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
master, copy = qftest.periodic_twin_bosses(gmsh.model.occ)
gmsh.option.setNumber("Mesh.Algorithm", 13)
gmsh.option.setNumber("Mesh.MeshSizeMax", 1.)
gmsh.logger.start()
try:
    gmsh.model.mesh.generate(2)
    error = ""
except Exception as e:
    error = str(e)
log = gmsh.logger.get()
label = "periodic tubes (fillets %d and %d)" % (master, copy)
check(not error, "%s: meshed without an error (%s)" % (label, error))
flips = [l for l in log if "Quadflow: parity" in l]
print(flips[-1] if flips else "no parity line")
pairs = copy_curve_counts()
check(len(pairs) >= 2 and all(a == b for _, _, a, b in pairs),
      "%s: every copy curve has its master's segment count (%s)" % (label, pairs))
stats = qftest.surface_stats()
gmsh.finalize()
qftest.check_stats(stats, 26, label)
check(not [s["tag"] for s in stats if s["triangles"] % 2],
      "%s: every surface has an even boundary" % label)
qftest.finish()
