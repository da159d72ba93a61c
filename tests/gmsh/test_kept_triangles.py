"""Every surface that ends with triangles while quads only were asked for is named in one
warning that says why ("Quadflow: surface N keeps T triangles: <reason>; kept the mesh of
<method> (k methods tried)"), and no other surface is.

1. wing_fuselage.step (Gmsh's benchmarks/step): at Gmsh's default size one small surface
   keeps triangles because the all-quad mesh the triangle-free finish makes of it has an
   inverted element; the warnings must match the written mesh surface for surface.
2. mambo_s34.step with the parity pass off (Mesh.QuadflowParity 0): each surface whose
   boundary has an odd number of segments keeps one triangle, by the user's choice: they
   are named in the Info line of the surfaces that keep triangles as the user's settings
   ask, with that reason, and not warned about."""
import os
import re

import qftest
from qftest import check, gmsh

KEEPS = re.compile(r"^Warning\s*: Quadflow: surface (\d+) keeps (\d+) triangles?: (.+)$", re.M)


def mesh(label, model, extra):
    """Meshes model with the executable; returns the warnings {tag: (count, reason)}, the
    per-surface stats of the written mesh and the log. Checks that the warnings name the
    surfaces that keep triangles and no others, unless the user's settings explain them."""
    out = os.path.join(qftest.OUT, "kept-triangles-%s.msh" % label)
    rc, log = qftest.run_gmsh([model, "-2", "-algo", "quadflow", "-o", out] + extra)
    check(rc == 0, "%s: gmsh exits with 0 (got %d)" % (label, rc))
    found = KEEPS.findall(log)
    print("\n".join(l for l in log.splitlines() if " keeps " in l))
    warned = {int(t): (int(n), why) for t, n, why in found}
    check(len(warned) == len(found), "%s: one warning per surface (%d warnings, %d surfaces)"
          % (label, len(found), len(warned)))
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(out)
    stats = qftest.surface_stats()
    gmsh.finalize()
    with_triangles = {s["tag"]: s["triangles"] for s in stats if s["triangles"]}
    if "user's settings ask" in log:
        return warned, stats, log
    check(with_triangles and with_triangles == {t: n for t, (n, _) in warned.items()},
          "%s: the surfaces warned about are those that keep triangles, with their counts "
          "(mesh %s, warnings %s)" % (label, with_triangles,
                                      {t: n for t, (n, _) in warned.items()}))
    for tag, (_, why) in warned.items():
        check(re.search(r"; kept the mesh of .+ \(\d+ methods? tried\)$", why) is not None,
              "%s: surface %d's warning names the mesh kept (%s)" % (label, tag, why))
    return warned, stats, log


def main():
    wing = os.path.join(qftest.BENCHMARKS, "step", "wing_fuselage.step")
    warned, _, _ = mesh("wing", wing, [])
    for tag, (_, why) in warned.items():
        check("triangle-free finish" in why,
              "wing: surface %d's reason is the triangle-free finish's (%s)" % (tag, why))

    # without the parity pass, odd boundaries are the user's choice: one Info line names
    # them all, no warning
    mambo = os.path.join(qftest.BENCHMARKS, "step", "mambo_s34.step")
    warned, stats, log = mesh("mambo-no-parity", mambo,
                              ["-setnumber", "Mesh.QuadflowParity", "0"])
    info = re.search(r"Quadflow: \d+ surfaces? keeps? triangles as the user's settings ask: "
                     r"([\d, ]+) \(an odd boundary, Mesh.QuadflowParity = 0\)$", log, re.M)
    named = {int(t) for t in info.group(1).split(",")} if info else set()
    kept = {s["tag"] for s in stats if s["triangles"]}
    check(kept and named == kept and not warned,
          "mambo without parity: the Info line names the surfaces that keep triangles, no "
          "warning (named %s, with triangles %s, warned %s)" % (sorted(named), sorted(kept),
                                                               sorted(warned)))
    check(all(s["triangles"] == 1 for s in stats if s["triangles"]),
          "mambo without parity: one triangle on each odd surface")
    qftest.finish()


if __name__ == "__main__":
    main()
