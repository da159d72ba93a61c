"""Mesh.QuadflowSubdivide: a model meshed at twice the size, then every quad split into four.

On benchmark models at 2% of the diagonal, each meshed with the option at 0 and at 1 (the
gmsh executable, one thread):
- exit 0, the log says the sizes were doubled and how many quads were split into how many
  (four times as many);
- all-quad, no invalid element, every interior node on its CAD surface (within 1e-6 of the
  diagonal: the split puts the new nodes on the CAD) and every curve with an even number of
  segments (each coarse segment split in two);
- about the quads asked for: between 0.7 and 1.5 times the option's at 0 (a mesh that kept
  the doubled sizes without the split would have about a quarter, a split of a mesh at the
  sizes asked for about four times as many);
- the same mesh byte for byte with -nt 2;
- the log's last count of interior irregular vertices (after the subdivision and its
  smoothing) is the written mesh's;
- where the split's smoothing re-split frozen corners with more interior irregular vertices
  (the log's smoothing line, A -> B), cavity remeshing ran again on those split surfaces
  (its line, X -> Y on them, Y below X) and the count after the subdivision is below B
  (mambo_s34 when this check was added: 128 -> 138 in the smoothing, 23 -> 19 on the 5
  surfaces, 134 at the end; 121 at the end at 8c13424);
- mambo_s34's split mesh has the quads and at most the irregular vertices, and within 0.001
  the SICN min and mean, it had at 8c13424, before that cavity remeshing left out Gmsh's
  smoothing of the whole surface after each round (patch 0019: 7768 quads, 121 irregular,
  min 0.3827, mean 0.9010);
- interior irregular vertices per quad below the option's at 0 and at most a bound set from
  QQS's figure for the same model. Measured here (build of the commit that added the option,
  2026-12-23): mambo_s34 138 of 7904 quads (0.0175) against 165 of 7396 (0.0223) at 0;
  CylinderInnerLoopCrossingSeam 26 of 1796 (0.0145) against 60 of 1437 (0.0418). QQS (at
  twice the size, as it subdivides, one thread; `python3 benchmarks/compare.py --methods
  quadflow,QQS --quadflow-size 0.85`, binaries of bf4196b): mambo_s34 0.0144 per quad,
  CylinderInnerLoopCrossingSeam 0.0054. The bounds, 1.35 and 3.2 times QQS's, are quadflow's
  ratios with about 10% to spare; without the option the ratios are 1.55 and 7.7.

On occ_large/ring.brep at 2% (8 interior irregular vertices on its coarse mesh; the split
leaves corners of about 165 degrees in one quad, which the smoothing re-split into five quads
each, 40 at the end before): the smoothing line says some surfaces kept the frozen corners the
split made, the mesh is all-quad with a min SICN within 0.02 of the 0.181 it had, and it has at
most 16 irregular vertices (8 with the lighter repair).

On periodic_box.geo (a box whose x = 1 face is a periodic copy of its x = 0 face): split, and
every node of the copy, the split's new ones too, paired with a node of its master at the
translate (within 1e-12), so that a periodic condition still holds on the written mesh.

Where the split leaves an element invalid that the coarse mesh had not (a plate with two
bosses, every edge above the plate filleted with radius 0.1, meshed at size 1: the new nodes
of a thin fillet's quads put on the CAD fold one of them, surface 24): the surfaces the split
made worse (invalid, or a minimum SICN more than 0.02 below the coarse mesh's) or left below
0.4 (the worst first, within a tenth of the quads) are named and meshed again from their split
curves, surface 24 among those kept so, and the model is not meshed again without the split;
the mesh is valid, all-quad and conforming (every edge of the closed solid's mesh in two
elements), its irregular vertices those of the stage line, and it is
neither the option-0 mesh nor the split alone (the split stays on the other surfaces).

Where a surface valid before the split is left invalid and cannot be meshed again alone (the
same plate with two equal bosses, the fillet round the second's top a periodic copy of the
first's: the split folds the first): a warning naming it, and the model meshed again without
the split, the same nodes and elements as with the option at 0, valid; a generate() after it
meshes again (GenerateMesh's lock released).

Where it cannot apply, in one process with OpenCASCADE geometry: a transfinite curve, and a
surface meshed by another algorithm, each get a warning naming the entity and the mesh the
option at 0 gives; curves meshed before the surfaces (generate(1), then generate(2)) an Info
line and no split; and after a subdivided run Mesh.MeshSizeFactor is what it was.
"""
import os
import re
import sys
from collections import Counter

import qftest
from qftest import check, gmsh

SIZE = 0.02
# model: (QQS's irregular vertices per quad, the most quadflow's may be as a multiple of it)
MODELS = {
    "step/mambo_s34.step": (0.0144, 1.35),
    "occ/CylinderInnerLoopCrossingSeam.brep": (0.0054, 3.2),
}
# mambo_s34 at SIZE with the option at 1, binaries of 8c13424 (before patch 0019 left Gmsh's
# smoothing of the whole surface out of the cavity remeshing of the repaired split surfaces):
# quads, interior irregular vertices, SICN min and mean; the same since, to within TOLERANCE
SPLIT_MESH_BEFORE = {"step/mambo_s34.step": (7768, 121, 0.3827, 0.9010)}
SPLIT_MESH_TOLERANCE = 0.001
QUADS_RANGE = (0.7, 1.5)
SPLIT_LINE = r"Quadflow: subdivision: (\d+) quads split into (\d+)"
COARSE_LINE = r"Quadflow: curves and surfaces meshed at 2 times the size"
FAILED_LINE = (r"Quadflow: the subdivision left an invalid element on surface (\d+), valid "
               r"before it, and meshing it again .* the model is meshed again without")
REMESHED_LINE = (r"Quadflow: subdivision: (\d+) surfaces the split made worse or left below "
                 r"SICN 0.4 \(([-0-9, ]+)\) "
                 r"meshed again at the model's size from the split curves, (\d+) of them "
                 r"kept so \(([-0-9, ]+|none)\), the others split; (\d+) more below SICN 0.4 "
                 r"left split, beyond 0.1 of the quads; (\d+) meshed more than 1.5 times finer, "
                 r"not compared")
BROKEN_SURFACE = 24  # the fillet torus the split folds
# ring.brep at 2%: 8 interior irregular vertices on the coarse mesh; the split's smoothing
# repaired 8 frozen corners into 40 before the lighter repair, and kept them at 8 after it,
# SICN min 0.181 both ways (binaries of 4af6be8 and of the commit that added it)
FROZEN_MODEL = "occ_large/ring.brep"
FROZEN_MIN = 0.181
FROZEN_IRREGULAR = 16
FILLET_RADIUS = 0.1
FILLET_SIZE = 1.
STAGE_LINE = (r"Quadflow: interior irregular vertices: .* (\d+) after the subdivision "
              r"\(Mesh.QuadflowSubdivide\)")
SMOOTHING_LINE = (r"Quadflow: subdivision: .*; smoothing: .* interior irregular vertices "
                  r"(\d+) -> (\d+) \((\d+) elements re-split at a frozen corner; (\d+) surfaces "
                  r"kept (\d+) frozen corners the split made, repairs that cost more irregular "
                  r"vertices\)")
REPAIRED_TOPOLOGY_LINE = (r"Quadflow: subdivision: cavity remeshing on the (\d+) split surfaces "
                          r"whose frozen corners the smoothing repaired or kept, (\d+) changed, "
                          r"interior irregular vertices (\d+) -> (\d+) on them")


def run(path, subdivide, out, threads=1):
    """The gmsh executable on path at SIZE; returns (exit code, log)."""
    return qftest.run_quadflow(path, out, SIZE, [("Mesh.QuadflowSubdivide", subdivide)],
                               threads)


def odd_curves(msh):
    """The curves of a written mesh with an odd number of segments."""
    gmsh.clear()
    gmsh.open(msh)
    segments = Counter()
    for _, tag in gmsh.model.getEntities(1):
        _, tags, _ = gmsh.model.mesh.getElements(1, tag)
        segments[tag] = sum(len(t) for t in tags)
    return sorted(tag for tag, n in segments.items() if n % 2)


def check_repaired_corners(name, log, irregular):
    """Where the split's smoothing re-split frozen corners with more irregular vertices, cavity
    remeshing on those surfaces took some back."""
    smoothing = re.findall(SMOOTHING_LINE, log)
    check(len(smoothing) == 1, "%s: the smoothing line counts irregular vertices" % name)
    if not smoothing:
        return
    before, after, resplit, _, _ = (int(x) for x in smoothing[0])
    print("%s: smoothing %d -> %d irregular (%d re-split), %d at the end"
          % (name, before, after, resplit, irregular))
    if after <= before:
        return
    again = re.findall(REPAIRED_TOPOLOGY_LINE, log)
    check(len(again) == 1 and int(again[0][3]) < int(again[0][2]),
          "%s: cavity remeshing on the repaired split surfaces, fewer irregular vertices (%s)"
          % (name, again))
    check(irregular < after, "%s: fewer irregular vertices at the end (%d) than the smoothing "
          "left (%d)" % (name, irregular, after))


def check_mesh_before(model, sub):
    """The split mesh has the quads, irregular vertices and SICN it had before patch 0019
    (SPLIT_MESH_BEFORE), where the model has a record."""
    if model not in SPLIT_MESH_BEFORE:
        return
    quads, irregular, low, mean = SPLIT_MESH_BEFORE[model]
    check(sub["quads"] == quads and sub["irregular"] <= irregular,
          "%s: %d quads and %d irregular vertices, as before patch 0019 (%d, %d)"
          % (model, sub["quads"], sub["irregular"], quads, irregular))
    check(sub["min"] >= low - SPLIT_MESH_TOLERANCE and sub["mean"] >= mean - SPLIT_MESH_TOLERANCE,
          "%s: SICN min %.4f mean %.4f, as before patch 0019 (%.4f, %.4f) within %g"
          % (model, sub["min"], sub["mean"], low, mean, SPLIT_MESH_TOLERANCE))


def check_frozen_corners_kept():
    """On ring.brep the split leaves corners of about 165 degrees in one quad where the coarse
    mesh had 150; a smoothing that keeps them, where that lowers no model minimum, makes far
    fewer irregular vertices than their repair into five quads."""
    path = os.path.join(qftest.BENCHMARKS, FROZEN_MODEL)
    msh = os.path.join(qftest.OUT, "ring-subdivide1.msh")
    rc, log = run(path, 1, msh)
    check(rc == 0, "ring: gmsh exits with 0 (%d)" % rc)
    smoothing = re.findall(SMOOTHING_LINE, log)
    check(len(smoothing) == 1, "ring: the smoothing line says what it kept (%s)" % smoothing)
    if not smoothing:
        return
    _, _, resplit, surfaces, corners = (int(x) for x in smoothing[0])
    m = qftest.measure(msh)
    print("ring: %d surfaces kept %d frozen corners, %d re-split; %d quads, %d irregular, "
          "SICN min %.3f mean %.3f" % (surfaces, corners, resplit, m["quads"], m["irregular"],
                                       m["min"], m["mean"]))
    check(surfaces > 0 and corners > 0, "ring: some surface kept its frozen corners")
    check(m["triangles"] == 0 and m["min"] >= FROZEN_MIN - 0.02,
          "ring: all-quad, min SICN %.3f at least %.3f - 0.02" % (m["min"], FROZEN_MIN))
    check(m["irregular"] <= FROZEN_IRREGULAR, "ring: %d irregular vertices, at most %d"
          % (m["irregular"], FROZEN_IRREGULAR))


def check_model(model, qqs_per_quad, bound):
    path, name, [(plain_msh, log0), (split_msh, log1)] = qftest.off_and_on(model, "subdivide",
                                                                          run)
    check(not re.search(SPLIT_LINE, log0) and not re.search(COARSE_LINE, log0),
          "%s: no subdivision with the option at 0" % name)
    check(re.search(COARSE_LINE, log1) is not None, "%s: the log says the sizes were doubled"
          % name)
    split = [(int(a), int(b)) for a, b in re.findall(SPLIT_LINE, log1)]
    check(len(split) == 1 and split[0][1] == 4 * split[0][0],
          "%s: one subdivision line, four quads for each (%s)" % (name, split))
    plain, sub = qftest.measure(plain_msh), qftest.measure(split_msh)
    print("%s: option 0: %d quads, %d irregular (%.4f per quad), SICN min %.3f mean %.3f; "
          "option 1: %d quads, %d irregular (%.4f), SICN min %.3f mean %.3f; QQS %.4f"
          % (name, plain["quads"], plain["irregular"], plain["irregular"] / plain["quads"],
             plain["min"], plain["mean"], sub["quads"], sub["irregular"],
             sub["irregular"] / sub["quads"], sub["min"], sub["mean"], qqs_per_quad))
    check(sub["triangles"] == 0 and sub["min"] > 0., "%s: all-quad and valid" % name)
    ratio = sub["quads"] / plain["quads"]
    check(QUADS_RANGE[0] <= ratio <= QUADS_RANGE[1], "%s: %.2f times the quads of the option "
          "at 0, within %s" % (name, ratio, QUADS_RANGE))
    odd = odd_curves(split_msh)
    check(not odd, "%s: every curve has an even number of segments (odd: %s)" % (name, odd))
    far = qftest.off_surface(path, split_msh, 1e-6 * qftest.diagonal(path))
    check(far == 0, "%s: every interior node on its surface (%d off)" % (name, far))
    stage = re.findall(STAGE_LINE, log1)
    check(len(stage) == 1 and int(stage[0]) == sub["irregular"],
          "%s: the log's count after the subdivision is the mesh's (%s, %d)"
          % (name, stage, sub["irregular"]))
    check_repaired_corners(name, log1, sub["irregular"])
    check_mesh_before(model, sub)
    per_quad = sub["irregular"] / sub["quads"]
    check(per_quad < plain["irregular"] / plain["quads"],
          "%s: fewer irregular vertices per quad than at 0" % name)
    check(per_quad <= bound * qqs_per_quad, "%s: irregular vertices per quad at most %g x QQS's"
          % (name, bound))
    threads_msh = os.path.join(qftest.OUT, name + "-subdivide1-nt2.msh")
    rc2, _ = run(path, 1, threads_msh, threads=2)
    check(rc2 == 0 and qftest.md5(threads_msh) == qftest.md5(split_msh),
          "%s: the same mesh byte for byte with 2 threads" % name)


def check_periodic():
    msh = os.path.join(qftest.OUT, "periodic_box-subdivide1.msh")
    rc, log = qftest.run_gmsh(["periodic_box.geo", "-2", "-o", msh, "-setnumber",
                               "Mesh.QuadflowSubdivide", "1"])
    check(rc == 0 and re.search(SPLIT_LINE, log) is not None, "periodic box: split (exit %d)"
          % rc)
    gmsh.clear()
    gmsh.open(msh)
    _, copies, masters, _ = gmsh.model.mesh.getPeriodicNodes(2, 2)
    nodes = len(gmsh.model.mesh.getNodes(2, 2, includeBoundary=True)[0])
    worst = 0.
    for c, m in zip(copies, masters):
        pc, pm = gmsh.model.mesh.getNode(c)[0], gmsh.model.mesh.getNode(m)[0]
        worst = max(worst, abs(pc[0] - pm[0] - 1.), abs(pc[1] - pm[1]), abs(pc[2] - pm[2]))
    check(len(copies) == nodes > 0 and worst <= 1e-12, "periodic box: every node of the copy "
          "paired with its master's translate (%d pairs of %d nodes, %g off)"
          % (len(copies), nodes, worst))


def square(occ, x0):
    return qftest.polygon(occ, [(x0, 0), (x0 + 1, 0), (x0 + 1, 1), (x0, 1)])


def mesh_log(subdivide, size=0.1, steps=(2,)):
    """Meshes the current model with quadflow at size; returns (log, quads)."""
    gmsh.option.setNumber("Mesh.Algorithm", 13)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    gmsh.option.setNumber("Mesh.QuadflowSubdivide", subdivide)
    gmsh.logger.start()
    for dim in steps:
        gmsh.model.mesh.generate(dim)
    log = "\n".join(gmsh.logger.get())
    gmsh.logger.stop()
    quads = sum(len(t) for _, tag in gmsh.model.getEntities(2)
                for t in gmsh.model.mesh.getElements(2, tag)[1])
    return log, quads


def not_applied(build, what, warning):
    """The option at 1 on the model build() makes: a warning matching warning, the mesh of
    the option at 0."""
    counts = []
    for subdivide in (0, 1):
        gmsh.clear()
        build(gmsh.model.occ)
        log, quads = mesh_log(subdivide)
        counts.append(quads)
    check(re.search(warning, log) is not None and not re.search(SPLIT_LINE, log),
          "%s: a warning naming it, no subdivision" % what)
    check(counts[0] == counts[1] > 0, "%s: the mesh of the option at 0 (%s quads)"
          % (what, counts))


def transfinite_curve(occ):
    square(occ, 0)
    occ.synchronize()
    gmsh.model.mesh.setTransfiniteCurve(1, 7)


def other_algorithm(occ):
    square(occ, 0)
    square(occ, 2)
    occ.synchronize()
    gmsh.model.mesh.setAlgorithm(2, 2, 6)


def filleted_bosses(occ):
    plate = occ.addBox(0, 0, 0, 20, 20, 2)
    bosses = [(3, occ.addCylinder(10, 10, 2, 0, 0, 5, 2)),
              (3, occ.addCylinder(4, 4, 2, 0, 0, 3, 1))]
    solid, _ = occ.fuse([(3, plate)], bosses)
    occ.synchronize()
    above = [t for _, t in gmsh.model.getEntities(1) if gmsh.model.getBoundingBox(1, t)[5] > 1e-6]
    occ.fillet([solid[0][1]], above, [FILLET_RADIUS])
    occ.synchronize()


def open_edges(msh):
    """Edges of a written surface mesh used by one element only (none on a closed solid's
    conforming mesh)."""
    gmsh.clear()
    gmsh.open(msh)
    uses = Counter()
    for _, tag in gmsh.model.getEntities(2):
        for t, _, nodes in zip(*gmsh.model.mesh.getElements(2, tag)):
            corners = 4 if t == qftest.MSH_QUA_4 else 3
            for e in range(0, len(nodes), corners):
                ring = [int(n) for n in nodes[e:e + corners]]
                for i in range(corners):
                    uses[frozenset((ring[i], ring[(i + 1) % corners]))] += 1
    return sum(1 for n in uses.values() if n == 1)


def check_split_that_fails():
    meshes, logs = [], []
    for subdivide in (0, 1):
        gmsh.clear()
        filleted_bosses(gmsh.model.occ)
        log, _ = mesh_log(subdivide, FILLET_SIZE)
        msh = os.path.join(qftest.OUT, "bosses-subdivide%d.msh" % subdivide)
        gmsh.write(msh)
        meshes.append(msh)
        logs.append(log)
    log = logs[1]
    remeshed = re.search(REMESHED_LINE, log)
    kept = qftest.tag_list(remeshed.group(4)) if remeshed else []
    check(remeshed is not None and BROKEN_SURFACE in kept and
          len(qftest.tag_list(remeshed.group(2))) == int(remeshed.group(1)) > len(kept) and
          not re.search(FAILED_LINE, log) and re.search(STAGE_LINE, log),
          "a split that leaves an invalid element: the surfaces it made worse named and "
          "meshed again from the split curves, the one it folded (%d) among those kept so, "
          "not all of them, the model not meshed again" % BROKEN_SURFACE)
    m = qftest.measure(meshes[1])
    stage = re.findall(STAGE_LINE, log)
    check(m["min"] > 0. and m["triangles"] == 0 and stage and int(stage[-1]) == m["irregular"],
          "... valid and all-quad (min SICN %.3f, %d triangles), the stage count the mesh's "
          "(%s, %d)" % (m["min"], m["triangles"], stage[-1:], m["irregular"]))
    gaps = open_edges(meshes[1])
    check(gaps == 0, "... conforming: every edge of the closed solid's mesh in two elements "
          "(%d in one)" % gaps)
    again = set(kept)
    gmsh.clear()
    gmsh.open(meshes[1])
    not_four = [tag for _, tag in gmsh.model.getEntities(2) if tag not in again and
                sum(len(t) for t in gmsh.model.mesh.getElements(2, tag)[1]) % 4]
    check(qftest.mesh_difference(meshes[0], meshes[1]) != 0. and not not_four,
          "... the split kept on the other surfaces: not the option-0 mesh, four quads for "
          "each coarse one on every surface not meshed again (not: %s)" % not_four)
    if not gmsh.isInitialized():  # mesh_difference ends its own session
        gmsh.initialize(readConfigFiles=False)
        gmsh.option.setNumber("General.Terminal", 0)


def check_unmended_split():
    meshes, logs = [], []
    for subdivide in (0, 1):
        gmsh.clear()
        master, _ = qftest.periodic_twin_bosses(gmsh.model.occ)
        log, _ = mesh_log(subdivide, FILLET_SIZE)
        msh = os.path.join(qftest.OUT, "twin-bosses-subdivide%d.msh" % subdivide)
        gmsh.write(msh)
        meshes.append(msh)
        logs.append(log)
    failed = re.search(FAILED_LINE, logs[1])
    check(failed is not None and int(failed.group(1)) == master and
          not re.search(STAGE_LINE, logs[1]),
          "a split that folds a fillet of a periodic pair (%d, not meshed again alone): a "
          "warning naming it, the model meshed again without the split" % master)
    m = qftest.measure(meshes[1])
    again = qftest.mesh_difference(meshes[0], meshes[1])
    if not gmsh.isInitialized():  # mesh_difference ends its own session
        gmsh.initialize(readConfigFiles=False)
        gmsh.option.setNumber("General.Terminal", 0)
    check(again == 0. and m["min"] > 0. and m["triangles"] == 0,
          "... the nodes and elements of the option at 0, valid and all-quad (difference %s, "
          "min SICN %.3f)" % (again, m["min"]))
    gmsh.clear()
    qftest.periodic_twin_bosses(gmsh.model.occ)
    gmsh.option.setNumber("Mesh.QuadflowSubdivide", 1)
    gmsh.model.mesh.generate(2)
    check(len(gmsh.model.mesh.getNodes()[0]) > 0, "... and a generate() after it meshes")


def check_where_it_cannot_apply():
    not_applied(transfinite_curve, "a transfinite curve",
                r"Mesh.QuadflowSubdivide not applied: curve 1 is transfinite")
    not_applied(other_algorithm, "a surface with another algorithm",
                r"Mesh.QuadflowSubdivide not applied: surface 2 has another algorithm")
    gmsh.clear()
    square(gmsh.model.occ, 0)
    gmsh.model.occ.synchronize()
    log, quads = mesh_log(1, steps=(1, 2))
    check("the curves are meshed already: no subdivision" in log and
          not re.search(SPLIT_LINE, log) and quads > 0,
          "curves meshed before the surfaces: an Info line, no subdivision")
    gmsh.clear()
    square(gmsh.model.occ, 0)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeFactor", 1.5)
    log, quads = mesh_log(1)
    factor = gmsh.option.getNumber("Mesh.MeshSizeFactor")
    check(re.search(SPLIT_LINE, log) is not None and factor == 1.5,
          "a subdivided run: Mesh.MeshSizeFactor is 1.5 again after it (%g)" % factor)
    gmsh.option.setNumber("Mesh.MeshSizeFactor", 1.)


def main():
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    models = sys.argv[1:] or list(MODELS)
    for model in models:
        check_model(model, *MODELS[model])
    check_frozen_corners_kept()
    check_periodic()
    check_split_that_fails()
    check_unmended_split()
    check_where_it_cannot_apply()
    gmsh.finalize()
    qftest.finish()


if __name__ == "__main__":
    main()
