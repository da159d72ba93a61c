"""Mesh.QuadflowTopology: cavity remeshing of the surfaces no whole-face pattern meshes, on
benchmark models at 2% of the diagonal, meshed with it off and on, and on a square whose
patterns are switched off (its ideal quad mesh, a grid, has no irregular vertex at all).

With the pass off, the mesh is the one quadflow makes without it: byte for byte the file of
the commit named below (its md5, from `gmsh MODEL -2 -algo quadflow -nt 1 -setnumber
Mesh.MeshSizeMax <0.02 x diagonal> -o x.msh`): 9739ee0, before the pass existed, for part;
dc536ef for mambo_s34, whose faces that no layout solved got patterns with corners taken as
flat there (9739ee0's md5 f2caf26177894c3f70cff9fc8fb84d5c until then), and the log has no
cavity line.

With it on:
- every surface is still all-quad and valid, no node on a curve or a point moved (a cavity
  is remeshed inside its boundary, node for node), and every interior node lies on its CAD
  surface (within 1e-6 of the diagonal: cavity remeshing places nodes on a triangulation of
  the surface, and quadflow projects them);
- interior irregular vertices (valence other than 4) are fewer, by what the log's cavity line
  says, and per quad at most a bound set from QQS's figure for the same model, so that losing
  the pass, or much of what it removes (on pattern faces too), fails. QQS's figure: QQS at
  twice the size, one thread, in `python3 benchmarks/compare.py --methods quadflow,QQS
  --quadflow-size 0.85` (binaries of commit 89d7d36, 2026-12-18; QQS's figures vary a little
  from run to run: 145 of 10527 and 79 of 5042 in the run of 8493786): mambo_s34 151 irregular
  vertices of 10487 quads (0.0144 per quad), part 90 of 5102 (0.0176). quadflow here (2%, one
  thread, the build of the commit that added pattern faces to the pass): mambo_s34 165 of 7396
  (0.0223, 1.55 x QQS's), part 74 of 4709 (0.0157, 0.89 x); the bounds are these ratios with
  about 10% to spare, not the structure target (at most QQS's), which quadflow does not reach
  on mambo_s34;
- the log's irregular vertices stage by stage (as the methods made them, after the
  triangle-free finish, after cavity remeshing) end at the written mesh's count, with the pass
  off and on, and without the finish the methods' own count is the mesh's;
- no warning from cavity remeshing's search for a cavity's sides: mambo_s34's surface 22 has a
  seam, and a cavity grown all around one of its nodes printed "cavity bdr edge not found
  around vertex N, shoud NOT happen" 133 times (the cavity is dropped; patch 0016 says so at
  verbosity 99 only);
- the model's minimum SICN is at most 0.02 lower, its mean SICN at most
  Mesh.QuadflowTopologyMeanLoss (0.01 by default) lower (the rules of
  quadflow::topology_floor and select_topology_changes);
- on CylinderInnerLoopCrossingSeam, where a bold pass takes one cavity below the surface's
  floor: at most 100 irregular vertices left of 609 (60 with a floor for every cavity, patch
  0012; 485 before it), all-quad, min and mean SICN within the same bounds;
- on the square: at most 2 irregular vertices left of the unstructured mesh's;
- on a trapezoid meshed by a pattern (quad4-u, 4 irregular vertices): fewer after the pass.

The search for a cavity pattern's chord sizes (patch 0018), on cylinder2 (Gmsh benchmarks,
2%; QQS at 4%), at verbosity 99: no search stops at its cap of 100 complete tries without a
solution (the Debug line of the patch), where the search of Gmsh 4.13.1 stopped there 448
times for quadflow and 214 for QQS (213 in another run: QQS's meshes differ from run to
run), on cavities whose lines cannot all hold (10 000 to 15 000 calls each: the time, not the
result); both algorithms remeshed cavities (so that a pass that tried none does not pass),
and quadflow's mesh is byte for byte the one of the search before the patch (commit b2aa67c's
build).

Mesh.QuadflowTopologyMeanLoss, on capot (Gmsh benchmarks, 2%): at 0, the mean SICN is not
lower than with the pass off; at its default, at most 0.01 lower, and irregular vertices fewer
than at 0, so that an option that changes nothing fails (57 irregular vertices with the pass
off, 41 at 0, the rule of commit 9592432, 29 at the default; mean SICN 0.9336, 0.9398, 0.9326,
with pattern faces in the pass).
"""
import os
import re
import sys

import qftest
from qftest import check, gmsh

# model: (md5 of the mesh with the pass off, the commit that made it, QQS's irregular
# vertices per quad, the most quadflow's may be as a multiple of it; see above)
MODELS = {
    "step/mambo_s34.step": ("3f8640a860292669c8fbb286ea3b50a7", "dc536ef", 0.0144, 1.7),
    "step/part.step": ("4739df8c7b1cbcd182a62f41a491c902", "9739ee0", 0.0176, 1.0),
}
SIZE = 0.02
SICN_LOSS = 0.02
MEAN_LOSS = 0.01  # Mesh.QuadflowTopologyMeanLoss's default
MEAN_LOSS_MODEL = "brep/capot.brep"
# 609 irregular vertices off; 485 left with the pass before patch 0012, 60 with it
FLOOR_MODEL = "occ/CylinderInnerLoopCrossingSeam.brep"
FLOOR_MODEL_MOST = 100
# patch 0018: see above
CHORD_SEARCH_MODEL = "brep/cylinder2.brep"
CHORD_SEARCH_MD5 = "093580159110e7665bd73d2a8fb9bb59"
SEARCH_CAPPED = "search for its chord sizes stopped"
QUADFLOW_CAVITY_LINE = r"Quadflow: cavity remeshing: (\d+) of \d+ surfaces changed"
QQS_CAVITY_LINE = r"remeshed \d+ singular and (\d+) quadrilateral cavities"
CAVITY_LINE = (r"Quadflow: cavity remeshing: (\d+) of (\d+) surfaces changed, interior "
               r"irregular vertices (\d+) -> (\d+)")
STAGE_LINE = (r"Quadflow: interior irregular vertices: (\d+) as the methods made them, (\d+) "
              r"after the triangle-free finish, (\d+) after cavity remeshing")


def run(path, topology, out, options=()):
    """The gmsh executable on path, as the md5 above was made, with options (pairs of a
    number option and its value); returns (exit code, log)."""
    return qftest.run_quadflow(path, out, SIZE,
                               [("Mesh.QuadflowTopology", topology)] + list(options))


def check_model(model, expected_md5, commit, qqs_per_quad, bound):
    path, name, [(off_msh, log0), (on_msh, log1)] = qftest.off_and_on(model, "topology", run)
    check(not re.search(CAVITY_LINE, log0), "%s: no cavity remeshing with the option at 0"
          % name)
    check(qftest.md5(off_msh) == expected_md5, "%s: with the option at 0, the mesh of %s byte "
          "for byte (md5 %s, expected %s)" % (name, commit, qftest.md5(off_msh), expected_md5))
    off, on = qftest.measure(off_msh), qftest.measure(on_msh)
    sides = [l for l in log1.splitlines() if l.startswith("Warning") and "cavity sides" in l]
    check(not sides, "%s: no warning from the search for a cavity's sides (%d: %s)"
          % (name, len(sides), sides[:1]))
    line = re.findall(CAVITY_LINE, log1)
    check(len(line) == 1, "%s: one cavity line in the log" % name)
    changed, surfaces, before, after = (int(x) for x in line[0]) if line else (0, 0, 0, 0)
    print("%s: irregular vertices %d -> %d (log: %d of %d surfaces changed, %d -> %d); "
          "quads %d -> %d; SICN min %.4f -> %.4f, mean %.4f -> %.4f; per quad %.4f, QQS %.4f"
          % (name, off["irregular"], on["irregular"], changed, surfaces, before, after,
             off["quads"], on["quads"], off["min"], on["min"], off["mean"], on["mean"],
             on["irregular"] / on["quads"], qqs_per_quad))
    check(changed > 0 and on["irregular"] < off["irregular"],
          "%s: fewer irregular vertices with the pass" % name)
    check(off["irregular"] - on["irregular"] == before - after,
          "%s: the model lost the irregular vertices the log says (%d, log %d)"
          % (name, off["irregular"] - on["irregular"], before - after))
    check(on["triangles"] == 0 and off["triangles"] == 0, "%s: all-quad" % name)
    check(on["min"] > 0., "%s: no invalid element" % name)
    check(on["min"] >= off["min"] - SICN_LOSS - 1e-9, "%s: min SICN at most %g lower"
          % (name, SICN_LOSS))
    check(on["mean"] >= off["mean"] - MEAN_LOSS - 1e-9, "%s: mean SICN at most %g lower"
          % (name, MEAN_LOSS))
    check(on["boundary"] == off["boundary"], "%s: the nodes on curves and points unchanged"
          % name)
    far = qftest.off_surface(path, on_msh, 1e-6 * qftest.diagonal(path))
    check(far == 0, "%s: every interior node on its surface (%d off)" % (name, far))
    check(on["irregular"] / on["quads"] <= bound * qqs_per_quad,
          "%s: irregular vertices per quad at most %g x QQS's" % (name, bound))
    check_stages(path, name, log0, off, log1, on)


def check_chord_search():
    """cylinder2: no search for chord sizes ends at its cap, quadflow's mesh unchanged."""
    path = os.path.join(qftest.BENCHMARKS, CHORD_SEARCH_MODEL)
    for algorithm, size, cavities in (("quadflow", SIZE, QUADFLOW_CAVITY_LINE),
                                      ("quadqs", 2 * SIZE, QQS_CAVITY_LINE)):
        msh = os.path.join(qftest.OUT, "chord-search-%s.msh" % algorithm)
        rc, log = qftest.run_quadflow(path, msh, size, [("General.Verbosity", 99)],
                                      algorithm=algorithm)
        check(rc == 0, "%s (%s): gmsh exits with 0 (%d)" % (CHORD_SEARCH_MODEL, algorithm, rc))
        # the cap's line is a Debug one: none without debugging proves nothing
        check(log.count("Debug   : ") > 100, "%s (%s): the log at verbosity 99"
              % (CHORD_SEARCH_MODEL, algorithm))
        capped = log.count(SEARCH_CAPPED)
        remeshed = sum(int(n) for n in re.findall(cavities, log))
        print("%s (%s): %d searches for chord sizes stopped at their cap; %d remeshed"
              % (CHORD_SEARCH_MODEL, algorithm, capped, remeshed))
        check(capped == 0, "%s (%s): no search for chord sizes stopped at its cap (%d)"
              % (CHORD_SEARCH_MODEL, algorithm, capped))
        check(remeshed > 0, "%s (%s): cavities remeshed" % (CHORD_SEARCH_MODEL, algorithm))
        if algorithm == "quadflow":
            check(qftest.md5(msh) == CHORD_SEARCH_MD5, "%s: the mesh of the search before "
                  "patch 0018 (md5 %s, expected %s)"
                  % (CHORD_SEARCH_MODEL, qftest.md5(msh), CHORD_SEARCH_MD5))


def stages(log):
    found = re.findall(STAGE_LINE, log)
    return tuple(int(x) for x in found[-1]) if found else None


def check_stages(path, name, log_off, off, log_on, on):
    """The log's irregular vertices stage by stage: with the pass off and on, the last stage's
    count is the written mesh's, the finish's the same in both runs; without the finish
    (Mesh.QuadflowAllQuad 0, Mesh.QuadflowSmoothing 0) the methods' own count is the mesh's."""
    s_off, s_on = stages(log_off), stages(log_on)
    print("%s: irregular vertices by stage, pass off %s, on %s" % (name, s_off, s_on))
    check(s_off is not None and s_on is not None, "%s: a stage line in the log" % name)
    if s_off is None or s_on is None:
        return
    check(s_off[2] == s_off[1] == off["irregular"] and s_on[2] == on["irregular"] and
          s_on[:2] == s_off[:2], "%s: the last stage's count is the mesh's (%d, %d)"
          % (name, off["irregular"], on["irregular"]))
    raw_msh = os.path.join(qftest.OUT, name + "-unfinished.msh")
    rc, log = run(path, 0, raw_msh, [("Mesh.QuadflowAllQuad", 0), ("Mesh.QuadflowSmoothing", 0)])
    raw = stages(log)
    check(rc == 0 and raw is not None and raw[0] == raw[2] == qftest.measure(raw_msh)["irregular"],
          "%s: without the finish, the methods' count is the mesh's (%s)" % (name, raw))


def check_mean_loss():
    """Mesh.QuadflowTopologyMeanLoss: how much of the mean SICN the pass may spend."""
    path = os.path.join(qftest.BENCHMARKS, MEAN_LOSS_MODEL)
    meshes = {}
    for name, topology, loss in (("off", 0, None), ("keep", 1, 0), ("default", 1, None)):
        msh = os.path.join(qftest.OUT, "capot-mean-loss-%s.msh" % name)
        options = [] if loss is None else [("Mesh.QuadflowTopologyMeanLoss", loss)]
        rc, _ = run(path, topology, msh, options)
        check(rc == 0, "capot (%s): gmsh exits with 0 (%d)" % (name, rc))
        meshes[name] = qftest.measure(msh)
    off, keep, default = meshes["off"], meshes["keep"], meshes["default"]
    print("capot: irregular vertices %d off, %d with the mean kept, %d with the default loss; "
          "mean SICN %.4f, %.4f, %.4f" % (off["irregular"], keep["irregular"],
                                         default["irregular"], off["mean"], keep["mean"],
                                         default["mean"]))
    check(keep["mean"] >= off["mean"] - 1e-9, "capot: at loss 0, mean SICN not lower")
    check(default["mean"] >= off["mean"] - MEAN_LOSS - 1e-9,
          "capot: at the default loss, mean SICN at most %g lower" % MEAN_LOSS)
    check(default["irregular"] < keep["irregular"],
          "capot: the default loss removes more irregular vertices than loss 0")
    check(default["triangles"] == 0 and default["min"] > 0., "capot: all-quad and valid")


def off_and_on(name, build, mesh):
    """The OpenCASCADE model build(occ) makes, meshed by mesh() (which returns Gmsh's log) with
    the pass off, then on; returns the measures and logs of both, off first."""
    measures, logs = [], []
    for topology in (0, 1):
        gmsh.clear()
        build(gmsh.model.occ)
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.QuadflowTopology", topology)
        logs.append(mesh())
        msh = os.path.join(qftest.OUT, "%s-topology%d.msh" % (name, topology))
        gmsh.write(msh)
        measures.append(qftest.measure(msh))
    gmsh.option.setNumber("Mesh.QuadflowTopology", 1)
    return measures, logs


def check_pattern_face():
    """A trapezoid (bases 2 and 1 long, 20 and 10 segments at size 0.1): its pattern, quad4-u,
    places 4 irregular vertices; cavity remeshing, which also runs on pattern meshes, leaves
    fewer."""
    (off, on), logs = off_and_on(
        "trapezoid", lambda occ: qftest.polygon(occ, [(0, 0), (2, 0), (1.5, 1), (0.5, 1)]),
        lambda: qftest.mesh_surfaces(0.1))
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0)
    for log in logs:
        check("pattern quad4-u" in log, "trapezoid: meshed by the quad4-u pattern")
    print("trapezoid: irregular vertices %d -> %d, min SICN %.3f -> %.3f"
          % (off["irregular"], on["irregular"], off["min"], on["min"]))
    check(off["irregular"] == 4, "trapezoid: the pattern's 4 irregular vertices without the "
          "pass (%d)" % off["irregular"])
    check(on["irregular"] < off["irregular"], "trapezoid: fewer after the pass")
    check(on["triangles"] == 0 and on["min"] > 0., "trapezoid: all-quad and valid")
    check(on["boundary"] == off["boundary"], "trapezoid: the boundary nodes unchanged")


def check_square():
    """A square meshed without patterns: PoP or Frontal-Delaunay + Blossom leave irregular
    vertices that a grid does not have; the pass removes all but 2 at most."""
    def mesh():
        gmsh.option.setNumber("Mesh.Algorithm", 13)
        gmsh.option.setNumber("Mesh.MeshSizeMax", 0.05)
        gmsh.model.mesh.generate(2)
        return ""

    gmsh.option.setNumber("Mesh.QuadflowPatterns", 0)
    (off, on), _ = off_and_on("square", lambda occ: occ.addRectangle(0, 0, 0, 1, 1), mesh)
    gmsh.option.setNumber("Mesh.QuadflowPatterns", 1)
    print("square without patterns: irregular vertices %d -> %d, quads %d -> %d, min SICN "
          "%.3f -> %.3f" % (off["irregular"], on["irregular"], off["quads"], on["quads"],
                            off["min"], on["min"]))
    check(off["irregular"] > 2, "square: the unstructured mesh has irregular vertices (%d)"
          % off["irregular"])
    check(on["irregular"] <= 2, "square: at most 2 left after the pass (%d)" % on["irregular"])
    check(on["triangles"] == 0 and on["min"] > 0., "square: all-quad and valid")
    check(on["boundary"] == off["boundary"], "square: the boundary nodes unchanged")


def check_cavity_floor():
    """CylinderInnerLoopCrossingSeam: a bold pass takes one cavity below the surface's floor;
    with a floor for every cavity (patch 0012) and the next try when a change alone would
    lower the mean too much, most irregular vertices still go."""
    path = os.path.join(qftest.BENCHMARKS, FLOOR_MODEL)
    meshes = {}
    for topology in (0, 1):
        msh = os.path.join(qftest.OUT, "cavity-floor-topology%d.msh" % topology)
        rc, _ = run(path, topology, msh)
        check(rc == 0, "%s (pass %d): gmsh exits with 0 (%d)" % (FLOOR_MODEL, topology, rc))
        meshes[topology] = qftest.measure(msh)
    off, on = meshes[0], meshes[1]
    print("%s: irregular vertices %d -> %d; SICN min %.4f -> %.4f, mean %.4f -> %.4f"
          % (FLOOR_MODEL, off["irregular"], on["irregular"], off["min"], on["min"],
             off["mean"], on["mean"]))
    check(on["irregular"] <= FLOOR_MODEL_MOST, "%s: at most %d irregular vertices left"
          % (FLOOR_MODEL, FLOOR_MODEL_MOST))
    check(on["triangles"] == 0 and on["min"] >= off["min"] - SICN_LOSS - 1e-9 and
          on["mean"] >= off["mean"] - MEAN_LOSS - 1e-9,
          "%s: all-quad, min SICN at most %g lower, mean at most %g lower"
          % (FLOOR_MODEL, SICN_LOSS, MEAN_LOSS))


gmsh.initialize(readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
for model in sys.argv[1:] or MODELS:
    check_model(model, *MODELS[model])
check_mean_loss()
check_cavity_floor()
check_chord_search()
check_pattern_face()
check_square()
gmsh.finalize()
qftest.finish()
