"""quadflow ends all-quad: geometry built with OpenCASCADE (planar faces with holes, fillets,
a cylinder with its seam, a sphere with its poles, a cone apex, a torus, a boolean cut) and
the real models given on the command line, each meshed with quadflow in this process. Every
surface must be meshed, every element valid, no surface may keep a triangle when its
boundary is even, and the run's summary must report what the finish did."""
import math
import os
import re
import sys

import qftest
from qftest import check, gmsh

SHAPES = {
    "plate with holes": lambda occ: occ.cut(
        [(2, occ.addRectangle(0, 0, 0, 4, 2))],
        [(2, occ.addDisk(1, 1, 0, 0.4, 0.4)), (2, occ.addDisk(3, 1, 0, 0.5, 0.3))]),
    "filleted box": lambda occ: occ.fillet([occ.addBox(0, 0, 0, 2, 1, 1)],
                                           [1, 2, 3, 4], [0.2]),
    "cylinder": lambda occ: occ.addCylinder(0, 0, 0, 0, 0, 2, 0.5),
    "sphere": lambda occ: occ.addSphere(0, 0, 0, 1),
    "cone": lambda occ: occ.addCone(0, 0, 0, 0, 0, 1.5, 0.8, 0),
    "torus": lambda occ: occ.addTorus(0, 0, 0, 1, 0.3),
    "box minus cylinder": lambda occ: occ.cut([(3, occ.addBox(0, 0, 0, 2, 2, 1))],
                                              [(3, occ.addCylinder(1, 1, -1, 0, 0, 3, 0.5))]),
}


# Shapes whose surfaces may keep triangles, printed but not required. The cone was one: Gmsh's
# periodic meshers failed on its lateral face in about 1 run of 16; it now gets the cone
# pattern (sectors of tri3 around the apex).
KNOWN_TRIANGLES = set()


def boundary_segments(tag):
    """Segments on the boundary of a surface, a curve bounding it twice (a seam) counted 0."""
    count = {}
    for dim, c in gmsh.model.getBoundary([(2, tag)], combined=False, oriented=False):
        count[abs(c)] = count.get(abs(c), 0) + 1
    n = 0
    for c, times in count.items():
        if times % 2:
            _, elements, _ = gmsh.model.mesh.getElements(1, c)
            n += sum(len(e) for e in elements)
    return n


def mesh_current(label, size):
    gmsh.option.setNumber("Mesh.Algorithm", 13)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    gmsh.option.setNumber("General.Terminal", 1)
    gmsh.logger.start()
    gmsh.model.mesh.generate(2)
    log = "\n".join(gmsh.logger.get())
    gmsh.logger.stop()
    stats = qftest.surface_stats()
    totals = qftest.check_stats(stats, len(gmsh.model.getEntities(2)), label)
    with_triangles = [(s["tag"], s["triangles"]) for s in stats
                      if s["triangles"] and boundary_segments(s["tag"]) % 2 == 0]
    if label in KNOWN_TRIANGLES:
        # printed, not required: see KNOWN_TRIANGLES
        print("known limitation, %s: surfaces with triangles %s" % (label, with_triangles))
    else:
        check(not with_triangles,
              "%s: every surface with an even boundary is all-quad (with triangles: %s)"
              % (label, with_triangles[:10]))
    check(re.search(r"Quadflow: finish: \d+ triangle pairs turned into quads", log) is not None,
          "%s: the summary reports the triangle-free finish" % label)
    qftest.record("all-quad " + label, totals)
    return totals


def main():
    gmsh.initialize(readConfigFiles=False)
    for label, build in SHAPES.items():
        gmsh.model.add(label)
        build(gmsh.model.occ)
        gmsh.model.occ.synchronize()
        x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
        diag = math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2)
        mesh_current(label, 0.04 * diag)
        gmsh.model.remove()
    # MODEL or MODEL@FRACTION: the mesh size as a fraction of the diagonal (default 3%)
    for arg in sys.argv[1:]:
        model, _, fraction = arg.partition("@")
        path = os.path.join(qftest.BENCHMARKS, model)
        gmsh.open(path)
        x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
        diag = math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2)
        mesh_current(arg, float(fraction or 0.03) * diag)
        gmsh.model.remove()
    gmsh.finalize()
    qftest.finish()


if __name__ == "__main__":
    main()
