"""The same mesh with 1 and 2 threads (-nt 1, -nt 2), and from one run to the next with one
thread: byte for byte, or apart by rounding only (reported; see same()). With -nt 2 the
surfaces are meshed on 2 threads (the log's time line says so).

A model meshed only with patterns, tube grids and sectors has no guiding field. A model with
Packing of Parallelograms surfaces goes through Gmsh's guiding field (a background
triangulation, cross fields, a size map in a view) and a 1D mesh sized by it. These made
such meshes change from run to run or with the thread count, and the build's patch to Gmsh
mends them:
- the guiding field's size smoothing and the cross fields' curve order followed memory
  addresses (two one-thread runs differed under address randomization);
- the background triangulation was made and numbered in parallel;
- the view's octree remembered the last element any thread found, so a curve's nodes depended
  on what the other thread looked up at the time;
- curve nodes were numbered in the order threads made them, and Packing of Parallelograms
  starts from boundary nodes in the order of their numbers;
- where a point is outside the view's triangles, the nearest of two nodes at the same
  distance came out of the k-d tree either way from run to run;
- with surfaces meshed in parallel: the initial triangulation's perturbation came from the
  shared rand(), boundary recovery split curves (and un-meshed other surfaces) while other
  threads read them, and one thread switched the model's background field off while another
  looked whether PoP had a guiding field.

usage: test_threads.py MODEL... (relative to the Gmsh source's benchmarks/ folder)
"""
import os
import sys

import qftest
from qftest import check


def mesh(model, threads, run=""):
    name = os.path.basename(model).split(".")[0]
    out = os.path.join(qftest.OUT, "%s-nt%d%s.msh" % (name, threads, run))
    if os.path.exists(out):
        os.remove(out)
    rc, log = qftest.run_gmsh([os.path.join(qftest.BENCHMARKS, model), "-2", "-algo",
                               "quadflow", "-nt", str(threads), "-o", out])
    check(rc == 0, "%s -nt %d: gmsh exits with 0 (got %d)" % (name, threads, rc))
    return out, log


def same(a, b, label):
    """Byte-identical, or apart by rounding only (qftest.ROUNDING; reported): what a tie broken
    by memory addresses would give (one did, on presse_asm.step, until the k-d tree of the
    guiding field broke its ties by coordinates)."""
    if not (os.path.exists(a) and os.path.exists(b)):
        return False
    d = qftest.mesh_difference(a, b)
    if d:
        print("  %s: not byte-identical, nodes apart by %s of the diagonal" %
              (label, "other counts" if d is None else "%.1e" % d))
    return d is not None and d <= qftest.ROUNDING


kinds = set()
for model in sys.argv[1:]:
    one, log = mesh(model, 1)
    again, _ = mesh(model, 1, "-again")
    two, log2 = mesh(model, 2)
    # the surfaces are meshed on both threads (Gmsh's own meshers one at a time)
    check("surfaces on 1 thread" in log and "surfaces on 2 threads" in log2,
          "%s: the surfaces are meshed on 1 thread with -nt 1 and on 2 with -nt 2" % model)
    kind = "no guiding field" if "no guiding field" in log else "guiding field and PoP"
    if kind != "no guiding field":
        check("Packing of Parallelograms" in log, "%s: some surface is meshed with PoP" % model)
    kinds.add(kind)
    check(same(one, again, "two -nt 1 runs"), "%s (%s): two runs with -nt 1 write the same "
          "mesh" % (model, kind))
    check(same(one, two, "-nt 1 and -nt 2"), "%s (%s): -nt 1 and -nt 2 write the same mesh" %
          (model, kind))

check(len(kinds) == 2, "the models include both kinds (with and without a guiding field)")
qftest.finish()
