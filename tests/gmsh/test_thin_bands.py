"""Thin bands in the global quantization: a narrow annulus or a short tube whose two sides
have different segment counts gets as many segments on both, so that one layer of quads
crosses it without transitions. Geometry built with OpenCASCADE: annuli whose circles are
one curve or two arcs (split where the other circle's arcs are split, and a quarter turn
away), a short cone frustum, and a wide annulus that must be left as it is. Each band must
end with equal counts on its two sides, all-quad, with a minimum SICN at the limit its cells'
aspect ratio allows; every surface's boundary stays even."""
import math
import re

import qftest
from qftest import check, gmsh


def circle_arcs(occ, radius, split):
    """A circle in the plane z = 0 as two half arcs, cut at angle split."""
    return [occ.addCircle(0, 0, 0, radius, angle1=split, angle2=split + math.pi),
            occ.addCircle(0, 0, 0, radius, angle1=split + math.pi, angle2=split + 2 * math.pi)]


def annulus(occ, outer, inner, split_outer=None, split_inner=None):
    def loop(radius, split):
        if split is None:
            return occ.addCurveLoop([occ.addCircle(0, 0, 0, radius)])
        return occ.addCurveLoop(circle_arcs(occ, radius, split))
    occ.addPlaneSurface([loop(outer, split_outer), loop(inner, split_inner)])
    occ.synchronize()
    occ.removeAllDuplicates()


def geo_annulus(outer, inner, turn):
    """The annulus with Gmsh's built-in kernel: the outer circle as four arcs, the inner one
    as three, turned by turn."""
    g = gmsh.model.geo
    c = g.addPoint(0, 0, 0)
    def circle(radius, n, start):
        pts = [g.addPoint(radius * math.cos(start + 2 * math.pi * k / n),
                          radius * math.sin(start + 2 * math.pi * k / n), 0) for k in range(n)]
        return g.addCurveLoop([g.addCircleArc(pts[k], c, pts[(k + 1) % n]) for k in range(n)])
    g.addPlaneSurface([circle(outer, 4, 0.), circle(inner, 3, turn)])
    g.synchronize()


def side_counts(surface):
    """Segment counts of each boundary loop of a surface (a seam left out): the loops are
    the curves' connected sets."""
    curves = [abs(t) for _, t in gmsh.model.getBoundary([(2, surface)], oriented=True,
                                                         combined=False)]
    seams = {c for c in curves if curves.count(c) > 1}
    curves = [c for c in curves if c not in seams]
    ends = {c: {p for _, p in gmsh.model.getBoundary([(1, c)], combined=False)} for c in curves}
    groups = []
    for c in curves:
        joined = [g for g in groups if any(ends[c] & ends[d] for d in g)]
        merged = {c}.union(*joined) if joined else {c}
        groups = [g for g in groups if g not in joined] + [merged]
    count = lambda c: len(gmsh.model.mesh.getElements(1, c)[1][0])
    return sorted(sum(count(c) for c in g) for g in groups)


def mesh(label, build, size):
    gmsh.clear()
    build(gmsh.model.occ)
    gmsh.model.occ.synchronize()
    log = qftest.mesh_surfaces(size)
    stats = qftest.surface_stats()
    qftest.check_stats(stats, len(gmsh.model.getEntities(2)), label)
    check("Could not" not in log, "%s: no warning of a failed projection or normal (%s)"
          % (label, [l for l in log.splitlines() if "Could not" in l][:2]))
    m = re.findall(r"Quadflow: parity .*?(\d+) odd after(?:, (\d+) thin bands)?", log)
    check(bool(m), "%s: the log has the parity line" % label)
    odd_after, bands = (int(m[-1][0]), int(m[-1][1] or 0)) if m else (-1, -1)
    check(odd_after == 0, "%s: no surface odd after the parity pass" % label)
    for _, s in gmsh.model.getEntities(2):
        n = sum(len(gmsh.model.mesh.getElements(1, abs(c))[1][0])
                for _, c in gmsh.model.getBoundary([(2, s)], combined=False))
        check(n % 2 == 0, "%s: surface %d has an even boundary (%d)" % (label, s, n))
    return stats, bands


def band_case(label, build, size, band_surface, floor):
    stats, bands = mesh(label, build, size)
    counts = side_counts(band_surface)
    s = next(x for x in stats if x["tag"] == band_surface)
    print("  %s: sides %s, %d quads, %d triangles, min SICN %.3f, %d thin bands"
          % (label, counts, s["quads"], s["triangles"], s["min_sicn"], bands))
    check(bands >= 1, "%s: the log counts the thin band (%d)" % (label, bands))
    check(len(counts) == 2 and counts[0] == counts[1],
          "%s: both sides have as many segments (%s)" % (label, counts))
    check(s["triangles"] == 0, "%s: the band is all-quad" % label)
    check(s["min_sicn"] >= floor, "%s: min SICN %.3f >= %g" % (label, s["min_sicn"], floor))


def main():
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    # cells about 4 x 1: the limit of their SICN is about 0.47. The two loops had 24 and 22
    # segments, and the ring pattern's two layers left min SICN 0.023
    band_case("annulus 15/14", lambda occ: annulus(occ, 15, 14), 4, 1, 0.4)
    # circles of two arcs each, cut at the same angle (bad_step_intersects.step's washers:
    # facing arcs of 11 and 12 segments folded the quads between them) and a quarter turn
    # apart
    band_case("annulus of arcs", lambda occ: annulus(occ, 15, 14, 0., 0.), 4, 1, 0.4)
    # arcs cut a quarter turn apart: the inner arcs' nodes are put where the outer nodes
    # project (0.20 with the size field's nodes), but the inner arcs' ends stay where the
    # CAD has them, up to half a segment from the nearest outer node: two sheared quads
    band_case("annulus of arcs, turned", lambda occ: annulus(occ, 15, 14, 0., math.pi / 2),
              4, 1, 0.25)
    # the built-in kernel (a plane surface's normal from the winding of its boundary, which
    # warned at points in the hole; its curves' own projection, which warned that it did not
    # converge)
    band_case("built-in annulus, arcs turned", lambda occ: geo_annulus(15, 14, 0.3), 4, 1, 0.3)
    # a chamfer: a cone frustum 1 high between radii 15 and 14 (was 0.26)
    band_case("short frustum", lambda occ: occ.addCone(0, 0, 0, 0, 0, 1, 15, 14), 4, 1, 0.5)

    # a wide annulus is no band: its loops keep the counts their lengths ask for
    stats, bands = mesh("wide annulus", lambda occ: annulus(occ, 15, 10), 2)
    counts = side_counts(1)
    print("  wide annulus: sides %s, %d thin bands" % (counts, bands))
    check(bands == 0 and counts == [32, 48],
          "wide annulus: left alone (sides %s, %d thin bands)" % (counts, bands))
    check(all(s["triangles"] == 0 for s in stats), "wide annulus: all-quad")
    gmsh.finalize()
    qftest.finish()


if __name__ == "__main__":
    main()
