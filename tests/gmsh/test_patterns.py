"""Quad patterns on disk-like faces (issue #4): plates built with OpenCASCADE whose side
counts call for each kind of pattern, a filleted box (curved four-sided faces), and the real
models given on the command line. On every face a pattern is expected on, the log must name
that pattern, the face must be all-quad with min SICN >= 0.5, its interior irregular
vertices must be exactly the pattern's, and its nodes must lie on the CAD surface."""
import math
import re
import sys

import qftest
from qftest import check, gmsh, polygon

# irregular interior vertices each pattern prescribes (patterns/README.md)
IRREGULAR = {"quad4": 0, "quad4-u": 4, "quad4-l": 2, "quad4-t": 2, "quad4-tu": 6, "tri3": 1,
             "pent5": 1, "pent5-t": 3, "disk0": 4, "lens2": 2, "drop1": 3,
             "hex6": 2, "hept7": 3, "oct8": 4,
             # and one boundary node of 3 quads
             "sliver3": 2}
IRREGULAR.update({k + "~": v for k, v in list(IRREGULAR.items())})
# faces with a seam: the structured grid of a tube or a torus, quad4-u cut open along the seam
IRREGULAR.update({"periodic grid (tube)": 0, "periodic grid (torus)": 0,
                  "quad4-u on a tube": 4})
# a whole sphere: a cube's faces projected on it, its 8 corners of 3 quads each
IRREGULAR["cube sphere"] = 8
# a cone: k sectors of tri3 around the apex, one valence-3 node each ("cone of k tri3"
# counts as k "cone sector"); the apex (k quads) is a point of the CAD, not interior
IRREGULAR["cone sector"] = 1


def half_disk(occ):
    arc = occ.addCircle(0, 0, 0, 1, angle1=0, angle2=math.pi)
    a, b = occ.addPoint(1, 0, 0), occ.addPoint(-1, 0, 0)
    occ.synchronize()
    line = occ.addLine(b, a)
    surface = occ.addPlaneSurface([occ.addCurveLoop([arc, line])])
    occ.removeAllDuplicates()
    return surface


def drop(occ):
    # a circle of radius 1 and the two tangents from (0, -2): one corner of 60 degrees, two
    # smooth junctions
    arc = occ.addCircle(0, 0, 0, 1, angle1=-math.pi / 6, angle2=7 * math.pi / 6)
    occ.synchronize()
    ends = [t for _, t in gmsh.model.getBoundary([(1, arc)], oriented=False)]
    tip = occ.addPoint(0, -2, 0)
    lines = [occ.addLine(tip, ends[0]), occ.addLine(ends[1], tip)]
    return occ.addPlaneSurface([occ.addCurveLoop([lines[0], arc, lines[1]])])


def regular(n, r=1.):
    return [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n))
            for k in range(n)]


def bent_polygon(occ, n, bend):
    """The corners of a regular n-gon joined by circle arcs bowed inwards, each arc turning by
    bend radians: a planar face whose n convex corners all turn by more than 360 / n degrees
    (a planar octagon of straight sides turns by 45 degrees at each corner, the limit of a
    corner)."""
    corners = regular(n)
    tags = [occ.addPoint(x, y, 0) for x, y in corners]
    arcs = []
    for k in range(n):
        a, b = corners[k], corners[(k + 1) % n]
        mx, my = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
        # the arc's centre on the chord's bisector, outside the polygon
        beyond = math.dist(a, b) / 2 / math.tan(bend / 2) / math.hypot(mx, my)
        centre = occ.addPoint(mx * (1 + beyond), my * (1 + beyond), 0)
        arcs.append(occ.addCircleArc(tags[k], centre, tags[(k + 1) % n]))
    return occ.addPlaneSurface([occ.addCurveLoop(arcs)])


# name: (builder, mesh size, the patterns expected on its faces)
SHAPES = {
    "box": (lambda occ: occ.addBox(0, 0, 0, 1, 1, 1), 0.1, {"quad4"}),
    "triangle": (lambda occ: polygon(occ, [(0, 0), (2, 0), (0.8, 1.5)]), 0.1, {"tri3"}),
    "pentagon": (lambda occ: polygon(occ, regular(5)), 0.1, {"pent5"}),
    "disk": (lambda occ: occ.addDisk(0, 0, 0, 1, 1), 0.1, {"disk0"}),
    # six to eight convex corners (issue 21): m - 4 vertices of valence 5
    "hexagon": (lambda occ: polygon(occ, regular(6)), 0.1, {"hex6"}),
    "heptagon": (lambda occ: polygon(occ, regular(7)), 0.1, {"hept7", "hept7~"}),
    "octagon of bent sides": (lambda occ: bent_polygon(occ, 8, 0.5), 0.1, {"oct8"}),
    # sides of 2 segments, which hex6 cannot take (two of its sides need 4): two opposite
    # corners taken as flat make it a quad of sides 4, 2, 4, 2 (min SICN about 0.69, kept
    # because the chain does no better; main() checks the log says so)
    "coarse hexagon": (lambda occ: polygon(occ, regular(6)), 0.5, {"quad4"}),
    "half disk": (half_disk, 0.1, {"lens2"}),
    "drop": (drop, 0.1, {"drop1"}),
    "trapezoid": (lambda occ: polygon(occ, [(0, 0), (2, 0), (1.5, 1), (0.5, 1)]), 0.1,
                  {"quad4-u"}),
    "kite": (lambda occ: polygon(occ, [(0, 0), (1, 0), (2, 2), (0, 1)]), 0.1,
             {"quad4-l", "quad4-l~", "quad4-t", "quad4-t~"}),
    # sides 1 and 2 longer than 3 and 4 by one segment each
    "skewed quad": (lambda occ: polygon(occ, [(0, 0), (1.05, 0), (1.05, 1.05), (0, 1)]), 0.1,
                    {"quad4-t", "quad4-t~"}),
    # a tube between two disks, a torus, frustums (their circles differ: sectors of quad4-u
    # around the tube, one U each)
    "cylinder": (lambda occ: occ.addCylinder(0, 0, 0, 0, 0, 2, 0.5), 0.1,
                 {"periodic grid (tube)", "disk0"}),
    "torus": (lambda occ: occ.addTorus(0, 0, 0, 1, 0.3), 0.1, {"periodic grid (torus)"}),
    # one face: a seam from pole to pole and the two poles' degenerate curves
    "sphere": (lambda occ: occ.addSphere(0.5, -1, 2, 1.3), 0.1, {"cube sphere"}),
    # half a ball: the half sphere's loop is two meridians and the two poles, a great circle
    # in one plane, whose map in space put every interior node of its disk0 on the rim
    # (SICN -1: Frontal-Delaunay + Blossom then, min 0.60); the nodes relaxed on the surface
    # instead (min about 0.85). The flat face is two half disks (lens2).
    "half sphere": (lambda occ: occ.addSphere(0, 0, 0, 1, angle3=math.pi), 0.1,
                    {"disk0", "lens2"}, 0.8),
    # the same facing inwards: a spherical cavity in a box
    "spherical cavity": (lambda occ: occ.cut([(3, occ.addBox(-2, -2, -2, 4, 4, 4))],
                                             [(3, occ.addSphere(0, 0, 0, 1))]), 0.2,
                         {"cube sphere", "quad4"}),
    # cones: the apex gets k sectors of tri3, k from the developed angle at the apex (169,
    # 345 and 203 degrees here: 2, 4 and 2 sectors); a fourth entry: the min SICN required
    # instead of 0.5
    "cone": (lambda occ: occ.addCone(0, 0, 0, 0, 0, 1.5, 0.8, 0), 0.1,
             {"cone sector", "disk0"}),
    "flat cone": (lambda occ: occ.addCone(0, 0, 0, 0, 0, 0.3, 1, 0), 0.1,
                  {"cone sector", "disk0"}),
    "cone, apex down": (lambda occ: occ.addCone(0, 0, 2, 0, 0, -2, 1.2, 0), 0.15,
                        {"cone sector", "disk0"}),
    # 53 degrees: two sectors of 160 and 200 degrees around the axis (an 18-segment rim)
    # folded the larger one's apex quad; 3 sectors instead (min SICN about 0.26)
    "sharp cone": (lambda occ: occ.addCone(0, 0, 0, 0, 0, 2, 0.3, 0), 0.1,
                   {"cone sector", "disk0"}, 0.2),
    # 114 degrees on a rim of 34 segments: two even sectors would be 16 and 18, the second past
    # half the turn, and its apex quad folded (SICN -0.83: Frontal-Delaunay then, with 2
    # triangles left); 3 sectors instead (Cone_1.brep of the Gmsh benchmarks at size 18.5 too)
    "slender cone": (lambda occ: occ.addCone(0, 0, 0, 0, 0, 3, 1, 0), 0.185,
                     {"cone sector", "disk0"}),
    "frustum": (lambda occ: occ.addCone(0, 0, 0, 0, 0, 1, 1, 0.85), 0.1,
                {"quad4-u on a tube", "disk0"}),
    "steep frustum": (lambda occ: occ.addCone(0, 0, 0, 0, 0, 1, 1, 0.6), 0.1,
                      {"quad4-u on a tube", "disk0"}),
    # a face with a hole: the O-grid of an annulus, sectors from the outer loop to the hole
    "annulus": (lambda occ: occ.cut([(2, occ.addDisk(0, 0, 0, 1, 1))],
                                    [(2, occ.addDisk(0, 0, 0, 0.5, 0.5))]), 0.05,
                {"ring of sectors"}),
    # every edge rounded: quarter-cylinders, and spherical triangles whose corner is a pole
    # of the sphere (a degenerate curve in the loop): any pattern, on every face
    "rounded box": (lambda occ: occ.fillet([occ.addBox(0, 0, 0, 2, 1, 1)], list(range(1, 13)),
                                           [0.2]), 0.05, set(IRREGULAR)),
    # the fillets are curved four-sided faces
    "filleted box": (lambda occ: occ.fillet([occ.addBox(0, 0, 0, 2, 1, 1)], [1, 2, 3, 4],
                                            [0.2]), 0.1, None),
}


def face_patterns(log):
    """{surface tag: pattern} from the dispatcher's debug lines is not available at the
    default verbosity: the summary's counts by method are used instead."""
    m = re.findall(r"Quadflow: \d+ surfaces? \((.*?)\), \d+ quads", log)
    counts = {}
    for part in (m[-1].split(", ") if m else []):
        n, method = part.split(" ", 1)
        counts[method] = counts.get(method, 0) + int(n)
    return counts


def interior_irregular(tag):
    """Interior nodes of a surface's mesh with a number of quads other than 4."""
    types, _, nodes = gmsh.model.mesh.getElements(2, tag)
    valence = {}
    for t, n in zip(types, nodes):
        k = 4 if t == qftest.MSH_QUA_4 else 3
        for v in n:
            valence[v] = valence.get(v, 0) + 1
    inner, _, _ = gmsh.model.mesh.getNodes(2, tag, includeBoundary=False)
    return sum(1 for v in inner if valence.get(v, 0) != 4)


def apex_valences():
    """Quads at each cone apex: the model points of Cone surfaces off every other surface."""
    cones = [t for _, t in gmsh.model.getEntities(2) if gmsh.model.getType(2, t) == "Cone"]
    others = set()
    for _, t in gmsh.model.getEntities(2):
        if t not in cones:
            others.update(p for _, p in gmsh.model.getBoundary([(2, t)], recursive=True))
    valences = []
    for t in cones:
        for _, p in gmsh.model.getBoundary([(2, t)], recursive=True):
            if p in others:
                continue
            node = gmsh.model.mesh.getNodes(0, p)[0][0]
            types, _, nodes = gmsh.model.mesh.getElements(2, t)
            valences.append(sum(list(n).count(node) for ty, n in zip(types, nodes)
                                if ty == qftest.MSH_QUA_4))
    return valences


def off_surface(tag):
    """Largest distance from a node of the surface's interior to the CAD surface."""
    _, coords, _ = gmsh.model.mesh.getNodes(2, tag, includeBoundary=False)
    if not len(coords):
        return 0.
    closest, _ = gmsh.model.getClosestPoint(2, tag, list(coords))
    return max(math.dist(coords[3 * k:3 * k + 3], closest[3 * k:3 * k + 3])
               for k in range(len(coords) // 3))


def mesh_and_check(label, size, expected, floor=0.5):
    log = qftest.mesh_surfaces(size)
    stats = qftest.surface_stats()
    qftest.check_stats(stats, len(gmsh.model.getEntities(2)), label)
    counts = face_patterns(log)
    patterns = {m[len("pattern "):]: n for m, n in counts.items() if m.startswith("pattern ")}
    # k sectors of quad4-u around a tube: "quad4-u xk on a tube", k times its irregular
    # vertices
    sectors = {}
    for name in list(patterns):
        m = re.match(r"quad4-u x(\d+) on a tube$", name)
        if m:
            sectors["quad4-u on a tube"] = sectors.get("quad4-u on a tube", 0) + \
                int(m.group(1)) * patterns.pop(name)
    for name, k in sectors.items():
        patterns[name] = patterns.get(name, 0) + k
    cones = {}
    for name in list(patterns):
        m = re.match(r"cone of (\d+) tri3$", name)
        if m:
            cones[int(m.group(1))] = cones.get(int(m.group(1)), 0) + patterns[name]
            patterns["cone sector"] = patterns.get("cone sector", 0) + \
                int(m.group(1)) * patterns.pop(name)
    if cones:
        print("  %s: cones by number of sectors %s" % (label, cones))
        check(sorted(apex_valences()) == sorted(k for k, n in cones.items() for _ in range(n)),
              "%s: each cone's apex has as many quads as the pattern has sectors (%s, "
              "sectors %s)" % (label, apex_valences(), cones))
    # a ring of k sectors: each sector quad4 (no irregular vertex) or quad4-u (four);
    # "ring of sectors" counts the sectors
    rings = 0
    for name in list(patterns):
        m = re.match(r"ring of (\d+) sectors$", name)
        if m:
            rings += int(m.group(1)) * patterns.pop(name)
    if rings:
        patterns["ring of sectors"] = rings
    line = re.findall(r"Quadflow: patterns: (\d+) of (\d+) disk surfaces.*?SICN min "
                      r"([\d.e+-]+) mean ([\d.e+-]+), (\d+) below", log)
    check(bool(line), "%s: the log has the patterns line" % label)
    print("  %s: %s; %s" % (label, counts, line[-1] if line else ""))
    if expected is not None:
        faces = sum(n for m, n in counts.items() if m.startswith("pattern "))
        check(set(patterns) <= expected and faces == len(stats),
              "%s: every face meshed by %s (got %s)" % (label, sorted(expected), counts))
    elif line:
        kept, candidates, pattern_min = int(line[-1][0]), int(line[-1][1]), float(line[-1][2])
        # issue 04's target is 85% on the MAMBO models at 2% of the diagonal; here a floor
        check(kept >= 0.7 * candidates, "%s: %d of %d disk faces by patterns (70%% at least)"
              % (label, kept, candidates))
        check(pattern_min >= 0.5, "%s: min SICN %.3f >= 0.5 over the pattern faces"
              % (label, pattern_min))
    worst = 1.
    for s in stats:
        if s["quads"] + s["triangles"] == 0:
            continue
        worst = min(worst, s["min_sicn"])
    if expected is not None:
        check(worst >= floor, "%s: min SICN %.3f >= %g on pattern faces" % (label, worst, floor))
        check(all(s["triangles"] == 0 for s in stats), "%s: all-quad" % label)
        irregular = sum(interior_irregular(s["tag"]) for s in stats)
        want = sum(IRREGULAR[p] * n for p, n in patterns.items() if p in IRREGULAR)
        sectors = patterns.get("ring of sectors", 0)
        if sectors:
            ring = irregular - want
            check(0 <= ring <= 4 * sectors and ring % 4 == 0,
                  "%s: %d interior irregular vertices in %d ring sectors (four per "
                  "quad4-u sector, none per quad4)" % (label, ring, sectors))
        else:
            check(irregular == want, "%s: %d interior irregular vertices, the "
                  "patterns prescribe %d" % (label, irregular, want))
    far = max(off_surface(s["tag"]) for s in stats)
    check(far < 1e-6 * 10, "%s: interior nodes on the CAD surface (%.2e)" % (label, far))
    return patterns


def main():
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    # the patterns' own meshes: cavity remeshing, after them, may merge or move the irregular
    # vertices a pattern places (test_topology.py checks that it does)
    gmsh.option.setNumber("Mesh.QuadflowTopology", 0)
    for label, (build, size, expected, *floor) in SHAPES.items():
        gmsh.clear()
        gmsh.model.add(label)
        build(gmsh.model.occ)
        gmsh.model.occ.synchronize()
        mesh_and_check(label, size, expected, *floor)

    # the coarse hexagon's quad4 is one with corners taken as flat
    gmsh.clear()
    gmsh.model.add("flattened")
    polygon(gmsh.model.occ, regular(6))
    gmsh.model.occ.synchronize()
    flat = re.findall(r"(\d+) with convex corners taken as flat", qftest.mesh_surfaces(0.5))
    check(flat == ["1"], "coarse hexagon: the patterns line counts 1 with convex corners taken "
          "as flat (got %s)" % flat)

    # patterns off: the same plate goes to Packing of Parallelograms
    gmsh.clear()
    gmsh.model.add("off")
    polygon(gmsh.model.occ, [(0, 0), (2, 0), (0.8, 1.5)])
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.QuadflowPatterns", 0)
    gmsh.option.setNumber("Mesh.Algorithm", 13)
    gmsh.logger.start()
    gmsh.model.mesh.generate(2)
    log = "\n".join(gmsh.logger.get())
    gmsh.logger.stop()
    check(not any(m.startswith("pattern") for m in face_patterns(log)),
          "Mesh.QuadflowPatterns = 0: no pattern used (%s)" % face_patterns(log))
    gmsh.option.setNumber("Mesh.QuadflowPatterns", 1)

    # real models: a share of the faces by patterns, everything valid and all-quad
    for model in sys.argv[1:]:
        gmsh.clear()
        gmsh.open(qftest.BENCHMARKS + "/" + model)
        diagonal = math.dist(*[gmsh.model.getBoundingBox(-1, -1)[k:k + 3] for k in (0, 3)])
        patterns = mesh_and_check(model, 0.02 * diagonal, None)
        print("  %s: %d faces by patterns" % (model, sum(patterns.values())))
    gmsh.finalize()
    qftest.finish()


if __name__ == "__main__":
    main()
