"""The Winslow smoother on real meshes: gmsh.model.mesh.optimize("QuadflowWinslow") on the
quadflow mesh of a benchmark model made without smoothing. Never worse (the minimum SICN of
every surface does not decrease, no element becomes invalid), better on average, and every
interior node stays on its CAD surface; nodes on curves do not move."""
import math
import os
import sys

import qftest
from qftest import check, gmsh

model = sys.argv[1] if len(sys.argv) > 1 else "step/mambo_s34.step"


def per_surface_min():
    return {s["tag"]: s["min_sicn"] for s in qftest.surface_stats() if s["min_sicn"] is not None}


def mean_sicn():
    values = []
    for _, tag in gmsh.model.getEntities(2):
        types, elements, _ = gmsh.model.mesh.getElements(2, tag)
        for tags in elements:
            if len(tags):
                values.extend(gmsh.model.mesh.getElementQualities(list(tags), "minSICN"))
    return sum(values) / len(values)


gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 1)
gmsh.open(os.path.join(qftest.BENCHMARKS, model))
x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
diag = math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2)
gmsh.option.setNumber("Mesh.Algorithm", 13)
gmsh.option.setNumber("Mesh.QuadflowSmoothing", 0)
gmsh.option.setNumber("Mesh.QuadflowPolish", 0)
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.03 * diag)
gmsh.model.mesh.generate(2)

before = per_surface_min()
mean_before = mean_sicn()
curve_nodes = {}
for dim in (0, 1):
    tags, coords, _ = gmsh.model.mesh.getNodes(dim, -1, includeBoundary=True)
    for i, t in enumerate(tags):
        curve_nodes[t] = coords[3 * i:3 * i + 3]

gmsh.logger.start()
gmsh.model.mesh.optimize("QuadflowWinslow")
log = "\n".join(gmsh.logger.get())
gmsh.logger.stop()
check("Quadflow: Winslow smoothing:" in log, "the smoother reports what it did")

after = per_surface_min()
worse = [(t, before[t], after[t]) for t in before if after[t] < before[t] - 1e-12]
check(not worse, "no surface's minimum SICN decreased (worse: %s)" % worse[:5])
check(min(after.values()) > 0, "every element valid after smoothing (min %g)"
      % min(after.values()))
mean_after = mean_sicn()
check(mean_after > mean_before, "mean SICN improved: %.4f -> %.4f" % (mean_before, mean_after))

moved = 0
for dim in (0, 1):
    tags, coords, _ = gmsh.model.mesh.getNodes(dim, -1, includeBoundary=True)
    for i, t in enumerate(tags):
        old = curve_nodes.get(t)
        if old is not None and max(abs(a - b) for a, b in zip(old, coords[3 * i:3 * i + 3])) > 0:
            moved += 1
check(moved == 0, "no node on a curve or a point moved (%d moved)" % moved)

off = 0
for _, tag in gmsh.model.getEntities(2):
    tags, coords, _ = gmsh.model.mesh.getNodes(2, tag)
    if not len(tags):
        continue
    closest, _ = gmsh.model.getClosestPoint(2, tag, list(coords))
    for i in range(len(tags)):
        d = math.dist(coords[3 * i:3 * i + 3], closest[3 * i:3 * i + 3])
        if d > 1e-6 * diag:
            off += 1
check(off == 0, "every interior node lies on its surface (within 1e-6 of the diagonal; %d off)"
      % off)
gmsh.finalize()
qftest.finish()
