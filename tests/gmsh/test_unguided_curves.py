"""Curves between surfaces left out of the guiding field keep the model's sizes.

Pump_Nut.brep (tests/data/cad/README.md): a plate with a hole and the hole's wall look fit for
patterns, so they are not in the background mesh the guiding field lives on. Gmsh meshes every
curve again with the field as size, which at a point outside the background mesh is the
nearest triangle's: a small feature's, 3017 segments on a circle of 12. quadflow meshes such
curves again with the model's sizes (Info line). The run must end within 60 s (it ran past
300 s before; QQS takes 26 s here), all-quad, valid, with a quad count of the order of QQS's,
at Gmsh's default size and at 2.5% of the diagonal.

The field is evaluated at every point the mesher tries, and Gmsh warned for each point of those
curves the background mesh holds no element at: 4301 warnings on occ_large/ring.brep at 2%
of the diagonal (Gmsh benchmarks), 7281 on statreport/sphere_Rhino3D_default.igs. A PostView
field now warns once (patch 0015), the others at verbosity 99 only: at most one such warning
per run, here and on ring.brep, which QQS meshes without any."""
import os

import qftest
from qftest import check

MODEL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "cad",
                     "Pump_Nut.brep")
SURFACES = 25
# QQS (11) makes 1,908 quads at Gmsh's default size (commit 7e077e8): 10 times that
MAX_QUADS = 20000
DIAGONAL = 86.168  # of its bounding box


def check_one_field_warning(label, log):
    misses = [l for l in log.splitlines() if "element found containing point" in l]
    check(len(misses) <= 1 and all("further points it holds no element at" in l
                                   for l in misses),
          "%s: at most one warning of a point the guiding field holds no element at, saying "
          "the others are not printed (%d: %s)" % (label, len(misses), misses[:2]))


def run(label, extra):
    out = os.path.join(qftest.OUT, "pump_nut-%s.msh" % label)
    try:
        rc, log = qftest.run_gmsh([MODEL, "-2", "-algo", "quadflow", "-o", out] + extra,
                                  timeout=60)
    except Exception as e:  # subprocess.TimeoutExpired
        rc, log = None, str(e)
    check(rc == 0, "%s: gmsh exits with 0 within 60 s (got %s)" % (label, rc))
    if rc != 0:
        return
    check_one_field_warning(label, log)
    remeshed = [l for l in log.splitlines() if "between surfaces left out of the guiding "
                "field meshed with the model's sizes" in l]
    print("\n".join(remeshed))
    check(len(remeshed) == 1, "%s: the Info line counts the curves meshed again" % label)
    row = qftest.check_mesh_file(out, SURFACES, label)
    check(row["triangles"] == 0, "%s: all-quad (%d triangles)" % (label, row["triangles"]))
    check(row["quads"] < MAX_QUADS, "%s: %d quads, fewer than %d" % (label, row["quads"],
                                                                     MAX_QUADS))


run("default size", [])
run("2.5% of the diagonal", ["-setnumber", "Mesh.MeshSizeMax", str(0.025 * DIAGONAL)])
RING = os.path.join(qftest.BENCHMARKS, "occ_large", "ring.brep")
RING_SIZE = 20.7846  # 2% of its diagonal
rc, log = qftest.run_gmsh([RING, "-2", "-algo", "quadflow", "-setnumber", "Mesh.MeshSizeMax",
                           str(RING_SIZE), "-o", os.path.join(qftest.OUT, "ring-2pct.msh")],
                          timeout=120)
check(rc == 0, "ring.brep at 2%%: gmsh exits with 0 (got %s)" % rc)
check_one_field_warning("ring.brep at 2%", log)
qftest.finish()
