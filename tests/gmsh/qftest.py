"""Helpers of quadflow's end-to-end tests: run the gmsh executable, read its mesh back.

Every test script takes its paths from the environment that tests/gmsh/CMakeLists.txt sets:
GMSH_EXE (the gmsh executable), GMSH_PYDIR (where gmsh.py and libgmsh.so are),
GMSH_BENCHMARKS (the benchmarks/ folder of the Gmsh source) and QUADFLOW_TEST_OUT (a folder
for output files).
"""
import csv
import hashlib
import math
import os
import re
import subprocess
import sys
from collections import Counter

GMSH_EXE = os.environ["GMSH_EXE"]
BENCHMARKS = os.environ.get("GMSH_BENCHMARKS", "")
OUT = os.environ.get("QUADFLOW_TEST_OUT", ".")
sys.path.insert(0, os.environ["GMSH_PYDIR"])
import gmsh  # noqa: E402

MSH_QUA_4 = 3
MSH_TRI_3 = 2

failures = []


def check(condition, message):
    """Records a failed expectation and goes on, so that one run reports them all."""
    print(("ok:   " if condition else "FAIL: ") + message, flush=True)
    if not condition:
        failures.append(message)


def finish():
    """Exits non-zero when an expectation failed."""
    if failures:
        print("%d expectation(s) failed:" % len(failures))
        for f in failures:
            print("  - " + f)
        sys.exit(1)
    print("all expectations hold")
    sys.exit(0)


def run_gmsh(args, timeout=900, cwd=None):
    """Runs the gmsh executable (in cwd: at verbosity 99 Gmsh writes debug files there);
    returns (exit code, combined output)."""
    p = subprocess.run([GMSH_EXE] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, errors="replace", timeout=timeout, stdin=subprocess.DEVNULL,
                       cwd=cwd)
    return p.returncode, p.stdout


def summary_surfaces(log):
    """The number of surfaces in quadflow's run summary ("Quadflow: 12 surfaces (...)")."""
    m = re.findall(r"Quadflow: (\d+) surfaces? \(", log)
    return int(m[-1]) if m else None


def count_cad_surfaces(path):
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    n = len(gmsh.model.getEntities(2))
    gmsh.finalize()
    return n


def polygon(occ, points):
    """A plane surface bounded by the polygon of points (x, y) in z = 0; returns its tag."""
    tags = [occ.addPoint(x, y, 0) for x, y in points]
    lines = [occ.addLine(tags[k], tags[(k + 1) % len(tags)]) for k in range(len(tags))]
    return occ.addPlaneSurface([occ.addCurveLoop(lines)])


def mesh_surfaces(size):
    """Meshes the current model in 2D with quadflow at one target size; returns Gmsh's log."""
    gmsh.option.setNumber("Mesh.Algorithm", 13)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    gmsh.option.setNumber("Mesh.MeshSizeMin", size)
    gmsh.logger.start()
    gmsh.model.mesh.generate(2)
    log = "\n".join(gmsh.logger.get())
    gmsh.logger.stop()
    return log


def surface_stats():
    """Per-surface element counts and minimum SICN of the current model's mesh."""
    stats = []
    for _, tag in gmsh.model.getEntities(2):
        quads = tris = other = 0
        min_sicn = None
        types, elements, _ = gmsh.model.mesh.getElements(2, tag)
        for t, tags in zip(types, elements):
            if t == MSH_QUA_4:
                quads += len(tags)
            elif t == MSH_TRI_3:
                tris += len(tags)
            else:
                other += len(tags)
            if len(tags):
                q = gmsh.model.mesh.getElementQualities(list(tags), "minSICN")
                m = min(q)
                min_sicn = m if min_sicn is None else min(min_sicn, m)
        stats.append({"tag": tag, "quads": quads, "triangles": tris, "other": other,
                      "min_sicn": min_sicn})
    return stats


def check_mesh_file(msh, expected_surfaces, label):
    """Checks a mesh written by gmsh: every surface meshed, every element valid.
    Returns the totals (quads, triangles, quad fraction, min SICN)."""
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(msh)
    stats = surface_stats()
    gmsh.finalize()
    return check_stats(stats, expected_surfaces, label)


def check_stats(stats, expected_surfaces, label):
    check(len(stats) == expected_surfaces,
          "%s: %d surfaces in the mesh, %d in the model" % (label, len(stats), expected_surfaces))
    empty = [s["tag"] for s in stats if s["quads"] + s["triangles"] + s["other"] == 0]
    check(not empty, "%s: every surface is meshed (empty: %s)" % (label, empty[:20]))
    other = sum(s["other"] for s in stats)
    check(other == 0, "%s: only linear triangles and quads (%d others)" % (label, other))
    sicn = [s["min_sicn"] for s in stats if s["min_sicn"] is not None]
    min_sicn = min(sicn) if sicn else None
    bad = [s["tag"] for s in stats if s["min_sicn"] is not None and s["min_sicn"] <= 0]
    check(min_sicn is not None and min_sicn > 0,
          "%s: every element valid, min SICN %s > 0 (invalid on surfaces %s)"
          % (label, min_sicn, bad[:20]))
    quads = sum(s["quads"] for s in stats)
    tris = sum(s["triangles"] for s in stats)
    frac = quads / (quads + tris) if quads + tris else 0.0
    print("quad fraction %s: %.4f (%d quads, %d triangles, min SICN %s)"
          % (label, frac, quads, tris, min_sicn), flush=True)
    return {"quads": quads, "triangles": tris, "quad_fraction": frac, "min_sicn": min_sicn}


def record(name, row):
    """Appends one row to QUADFLOW_TEST_OUT/quad_fraction.csv (the record of each run)."""
    path = os.path.join(OUT, "quad_fraction.csv")
    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        w = csv.writer(f)
        if new:
            w.writerow(["test", "quads", "triangles", "quad_fraction", "min_sicn"])
        w.writerow([name, row["quads"], row["triangles"], "%.4f" % row["quad_fraction"],
                    row["min_sicn"]])


def md5(path):
    """The md5 of a file's bytes, as hex."""
    with open(path, "rb") as f:
        return hashlib.md5(f.read()).hexdigest()


# two meshes whose nodes are at most this far apart (over the diagonal), with the same
# entities and counts, differ by rounding only: what a tie broken by memory addresses gives
ROUNDING = 1e-8


def mesh_difference(path_a, path_b):
    """How far apart two mesh files are: 0. when byte-identical; else the largest distance
    between matching nodes (each entity's nodes sorted by coordinates) over the diagonal of
    the first mesh's box; None when the entities or their node and element counts differ."""
    with open(path_a, "rb") as fa, open(path_b, "rb") as fb:
        if fa.read() == fb.read():
            return 0.
    meshes = []
    for path in (path_a, path_b):
        gmsh.initialize(readConfigFiles=False)
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(path)
        mesh = {}
        for dim, tag in gmsh.model.getEntities():
            _, xyz, _ = gmsh.model.mesh.getNodes(dim, tag, includeBoundary=False)
            types, elements, _ = gmsh.model.mesh.getElements(dim, tag)
            nodes = sorted(tuple(xyz[i:i + 3]) for i in range(0, len(xyz), 3))
            mesh[(dim, tag)] = (nodes, [(t, len(e)) for t, e in zip(types, elements)])
        box = gmsh.model.getBoundingBox(-1, -1)
        gmsh.finalize()
        meshes.append((mesh, box))
    (a, box), (b, _) = meshes
    if a.keys() != b.keys():
        return None
    worst = 0.
    for key in a:
        if len(a[key][0]) != len(b[key][0]) or a[key][1] != b[key][1]:
            return None
        for p, q in zip(a[key][0], b[key][0]):
            worst = max(worst, max(abs(p[i] - q[i]) for i in range(3)))
    span = sum((box[i + 3] - box[i]) ** 2 for i in range(3)) ** 0.5
    return worst / span if span > 0. else worst


def diagonal(path):
    """The bounding-box diagonal of the model in path (gmsh initialized; the model replaced)."""
    gmsh.clear()
    gmsh.open(path)
    x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
    return math.dist((x0, y0, z0), (x1, y1, z1))



def run_quadflow(path, out, size, options=(), threads=1, algorithm="quadflow"):
    """The gmsh executable on path with quadflow (or another algorithm) in 2D at size times
    the model's diagonal, written to out (removed first), with options (pairs of a number
    option and its value), in OUT; returns (exit code, log)."""
    if os.path.exists(out):
        os.remove(out)
    settings = [["-setnumber", name, str(value)] for name, value in options]
    return run_gmsh([path, "-2", "-algo", algorithm, "-nt", str(threads), "-o", out,
                     "-setnumber", "Mesh.MeshSizeMax", repr(size * diagonal(path))] +
                    sum(settings, []), cwd=OUT)


def off_and_on(model, suffix, run):
    """Meshes the benchmark model with an option at 0 and at 1 through run(path, value, out),
    into OUT/<name>-<suffix>0.msh and ...1.msh, and checks both exit with 0; returns the path,
    the model's name and [(mesh file, log)] for 0 and 1."""
    path = os.path.join(BENCHMARKS, model)
    name = os.path.basename(model).split(".")[0]
    runs = []
    for value in (0, 1):
        msh = os.path.join(OUT, "%s-%s%d.msh" % (name, suffix, value))
        rc, log = run(path, value, msh)
        runs.append((msh, log, rc))
    check(runs[0][2] == 0 and runs[1][2] == 0, "%s: gmsh exits with 0 (%d, %d)"
          % (name, runs[0][2], runs[1][2]))
    return path, name, [(msh, log) for msh, log, _ in runs]

def off_surface(path, msh, tolerance):
    """Interior nodes of a written mesh farther than tolerance from their CAD surface."""
    gmsh.clear()
    gmsh.open(path)
    gmsh.merge(msh)
    far = 0
    for _, tag in gmsh.model.getEntities(2):
        _, coords, _ = gmsh.model.mesh.getNodes(2, tag)
        for i in range(0, len(coords), 3):
            xyz = list(coords[i:i + 3])
            closest, _ = gmsh.model.getClosestPoint(2, tag, xyz)
            far += math.dist(xyz, closest) > tolerance
    return far


def periodic_twin_bosses(occ, radius=2., fillet=0.1):
    """A 20 x 20 x 2 plate with two bosses of the given radius, 5 high, 10 apart along x, every
    edge above the plate filleted; the fillet round the second boss's top a periodic copy of the
    first's (translation 10 along x). Returns (master, copy) surface tags."""
    plate = occ.addBox(0, 0, 0, 20, 20, 2)
    bosses = [(3, occ.addCylinder(x, 10, 2, 0, 0, 5, radius)) for x in (5, 15)]
    solid, _ = occ.fuse([(3, plate)], bosses)
    occ.synchronize()
    above = [t for _, t in gmsh.model.getEntities(1)
             if gmsh.model.getBoundingBox(1, t)[5] > 1e-6]
    occ.fillet([solid[0][1]], above, [fillet])
    occ.synchronize()
    tops = sorted((gmsh.model.getBoundingBox(2, t)[0], t) for _, t in gmsh.model.getEntities(2)
                  if gmsh.model.getType(2, t) == "Torus" and
                  gmsh.model.getBoundingBox(2, t)[2] > 6)
    master, copy = tops[0][1], tops[1][1]
    gmsh.model.mesh.setPeriodic(2, [copy], [master],
                                [1, 0, 0, 10, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    return master, copy


def tag_list(ranges):
    """The tags of a log's "1, 5-7, 10" (quadflow's ranges of entity tags; "none": none)."""
    tags = []
    for part in ([] if ranges == "none" else ranges.split(",")):
        first, _, last = part.strip().partition("-")
        tags += range(int(first), int(last or first) + 1)
    return tags


def measure(msh):
    """Counts, qualities and boundary nodes of a written mesh."""
    gmsh.clear()
    gmsh.open(msh)
    quads = triangles = 0
    sicn = []
    valence = Counter()
    interior = set()
    for _, tag in gmsh.model.getEntities(2):
        node_tags, _, _ = gmsh.model.mesh.getNodes(2, tag)
        interior.update(int(t) for t in node_tags)
        types, tags, nodes = gmsh.model.mesh.getElements(2, tag)
        for t, ts, ns in zip(types, tags, nodes):
            quads += len(ts) if t == MSH_QUA_4 else 0
            triangles += len(ts) if t == MSH_TRI_3 else 0
            sicn += list(gmsh.model.mesh.getElementQualities(list(ts), "minSICN"))
            for n in ns:
                valence[int(n)] += 1
    boundary = set()
    for dim in (0, 1):
        _, coords, _ = gmsh.model.mesh.getNodes(dim, -1, includeBoundary=True)
        boundary.update(tuple(coords[i:i + 3]) for i in range(0, len(coords), 3))
    irregular = sum(1 for v in interior if valence[v] != 4)
    return {"quads": quads, "triangles": triangles, "irregular": irregular,
            "min": min(sicn), "mean": sum(sicn) / len(sicn), "boundary": boundary}
