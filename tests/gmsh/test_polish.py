"""Mesh.QuadflowPolish: the polish of the worst elements, on benchmark models meshed with it off
and on. It moves interior nodes only: the same elements over the same nodes, nodes on curves
and points where they were, every interior node on its CAD surface. No surface's minimum SICN
falls. On the first model the model's minimum rises by more than 0.05 (mambo_s34 at 2% of the
diagonal: 0.374 -> 0.500, one node moved, when this test was written; part.step: 173 nodes
moved, 0.0203 -> 0.0206, its worst element is at a CAD corner). The log says how many nodes
moved."""
import math
import os
import re
import sys

import qftest
from qftest import check, gmsh

models = sys.argv[1:] or ["step/mambo_s34.step", "step/part.step"]


def mesh(model, polish):
    gmsh.clear()
    gmsh.open(os.path.join(qftest.BENCHMARKS, model))
    x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
    diag = math.dist((x0, y0, z0), (x1, y1, z1))
    gmsh.option.setNumber("Mesh.QuadflowPolish", polish)
    # the polish alone: cavity remeshing after it would remesh the two meshes differently
    gmsh.option.setNumber("Mesh.QuadflowTopology", 0)
    gmsh.option.setNumber("Mesh.Algorithm", 13)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.02 * diag)
    gmsh.logger.start()
    gmsh.model.mesh.generate(2)
    log = "\n".join(gmsh.logger.get())
    gmsh.logger.stop()
    stats = {s["tag"]: s for s in qftest.surface_stats()}
    elements = {}
    for _, tag in gmsh.model.getEntities(2):
        types, tags, nodes = gmsh.model.mesh.getElements(2, tag)
        elements[tag] = [list(n) for n in nodes]
    boundary = {}
    for dim in (0, 1):
        tags, coords, _ = gmsh.model.mesh.getNodes(dim, -1, includeBoundary=True)
        for i, t in enumerate(tags):
            boundary[t] = tuple(coords[3 * i:3 * i + 3])
    interior = {}
    for _, tag in gmsh.model.getEntities(2):
        tags, coords, _ = gmsh.model.mesh.getNodes(2, tag)
        for i, t in enumerate(tags):
            interior[t] = (tag, tuple(coords[3 * i:3 * i + 3]))
    moved = re.search(r"polish: (\d+) nodes moved", log)
    return {"log": log, "stats": stats, "elements": elements, "boundary": boundary,
            "interior": interior, "moved": int(moved.group(1)) if moved else None,
            "diag": diag}


gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 1)
for k, model in enumerate(models):
    off = mesh(model, 0)
    on = mesh(model, 1)

    check(off["moved"] == 0, "with Mesh.QuadflowPolish = 0 no node is polished (log: %s)"
          % off["moved"])
    check(on["moved"] is not None and on["moved"] > 0,
          "the finish's log line says how many nodes the polish moved (%s)" % on["moved"])
    check(on["elements"] == off["elements"], "the same elements over the same nodes")
    check(on["boundary"] == off["boundary"], "nodes on curves and points did not move")
    check(set(on["interior"]) == set(off["interior"]), "the same interior nodes")
    changed = sum(1 for t in on["interior"] if on["interior"][t][1] != off["interior"][t][1])
    check(changed > 0, "interior nodes moved (%d)" % changed)

    worse = [(t, off["stats"][t]["min_sicn"], on["stats"][t]["min_sicn"]) for t in off["stats"]
             if on["stats"][t]["min_sicn"] < off["stats"][t]["min_sicn"] - 1e-12]
    check(not worse, "no surface's minimum SICN fell (worse: %s)" % worse[:5])
    raised = [t for t in off["stats"]
              if on["stats"][t]["min_sicn"] > off["stats"][t]["min_sicn"] + 0.05]
    if k == 0:
        check(raised, "%s: the polish raised some surface's minimum SICN by more than 0.05"
              % model)
    before = min(s["min_sicn"] for s in off["stats"].values())
    after = min(s["min_sicn"] for s in on["stats"].values())
    print("%s: min SICN %.4f -> %.4f, %d nodes polished, %d surfaces raised by > 0.05"
          % (model, before, after, on["moved"] or 0, len(raised)))
    if k == 0:
        check(after > before + 0.05, "%s: the model's minimum SICN rose: %.4f -> %.4f"
              % (model, before, after))
    else:
        check(after >= before, "%s: the model's minimum SICN did not fall: %.4f -> %.4f"
              % (model, before, after))

    # every interior node on its surface
    gmsh.clear()
    gmsh.open(os.path.join(qftest.BENCHMARKS, model))
    far = 0
    for t, (tag, xyz) in on["interior"].items():
        closest, _ = gmsh.model.getClosestPoint(2, tag, list(xyz))
        if math.dist(xyz, closest) > 1e-6 * on["diag"]:
            far += 1
    check(far == 0, "every interior node lies on its surface (within 1e-6 of the diagonal; "
          "%d off)" % far)
gmsh.finalize()
qftest.finish()
