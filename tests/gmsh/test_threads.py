"""The same mesh with 1 and 2 threads (-nt 1, -nt 2), and from one run to the next with one
thread: byte for byte, or apart by rounding only (reported; see same()). With -nt 2 the
surfaces are meshed two at a time (the log's time line counts how many were being meshed at
once; the thread count alone is only the team's size).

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
  looked whether PoP had a guiding field;
- cavity remeshing (Mesh.QuadflowTopology) sorted nodes and elements by address, knew the
  cavities it had tried by their quads' addresses (which the allocator reuses), broke ties by
  the order of hash maps keyed by addresses, and stopped its smoothing by CPU time (i12o_s5
  came out with 164 to 300 irregular vertices left from run to run on two threads). The
  models below include ones whose meshes it changes, which the test checks in the log.

usage: test_threads.py MODEL... (relative to the Gmsh source's benchmarks/ folder)
"""
import os
import re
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


def at_once(log):
    """The most surfaces the log says were being meshed at the same time."""
    m = re.findall(r"surfaces on \d+ threads?, at most (\d+) at once", log)
    return int(m[-1]) if m else 0


def pop_surfaces(log):
    """Surfaces whose kept mesh is Packing of Parallelograms', from the run's summary."""
    m = re.findall(r"Quadflow: \d+ surfaces? \(([^)]*)\)", log)
    counts = re.findall(r"(\d+) PoP \+ Blossom", m[-1]) if m else []
    return int(counts[0]) if counts else 0


def cavities_changed(log):
    """Surfaces whose mesh cavity remeshing changed, from the run's cavity line."""
    m = re.findall(r"Quadflow: cavity remeshing: (\d+) of \d+ surfaces changed", log)
    return int(m[-1]) if m else 0


kinds = set()
most_at_once = 0
remeshed = 0
for model in sys.argv[1:]:
    one, log = mesh(model, 1)
    again, _ = mesh(model, 1, "-again")
    two, log2 = mesh(model, 2)
    # surfaces meshed at the same time on two threads (Gmsh's own meshers one at a time): on a
    # model of 40 surfaces or more, always; on a smaller one only when the threads happen to
    # overlap (cube_filet, 25 surfaces, mostly quick patterns: 1 of 3 runs did)
    check(at_once(log) == 1, "%s: one surface at a time with -nt 1" % model)
    if (qftest.summary_surfaces(log2) or 0) >= 40:
        check(at_once(log2) == 2, "%s: two surfaces at once with -nt 2 (got %d)"
              % (model, at_once(log2)))
    most_at_once = max(most_at_once, at_once(log2))
    kind = "no guiding field" if "no guiding field" in log else "guiding field and PoP"
    if kind != "no guiding field":
        check(pop_surfaces(log) > 0, "%s: some surface keeps Packing of Parallelograms' mesh "
              "(%d in the summary)" % (model, pop_surfaces(log)))
    kinds.add(kind)
    remeshed += cavities_changed(log)
    check(same(one, again, "two -nt 1 runs"), "%s (%s): two runs with -nt 1 write the same "
          "mesh" % (model, kind))
    check(same(one, two, "-nt 1 and -nt 2"), "%s (%s): -nt 1 and -nt 2 write the same mesh" %
          (model, kind))

check(len(kinds) == 2, "the models include both kinds (with and without a guiding field)")
check(most_at_once == 2, "some model had two surfaces meshed at once with -nt 2")
check(remeshed > 0, "cavity remeshing changed some surface's mesh (%d surfaces)" % remeshed)
qftest.finish()
