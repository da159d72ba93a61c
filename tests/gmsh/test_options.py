"""What each of quadflow's options changes, end to end on MAMBO's s34 (46 surfaces, Gmsh's
default size), against a run with the defaults. Each check names an effect that only the
option can have, so that an option that is read but ignored fails:
- Mesh.QuadflowAllQuad = 0: the triangles the methods leave stay (0 with the default);
- Mesh.QuadflowSmoothing = 0, set through the API before gmsh.model.mesh.generate(2): no
  smoothing patch, and another mesh;
- Mesh.QuadflowPatternQuality: a pattern mesh at or above it is kept without trying PoP, so
  more surfaces keep a pattern at 0 than at the default 0.5, and fewer at 1.01 (none
  reaches it: every pattern competes with the methods);
- Mesh.QuadflowMinQuality = 0.3: a method's mesh below it sends the surface to the next
  method, so more surfaces need a fallback (patterns off on both sides);
- Mesh.QuadflowParity = 2: the seed's elimination with weights 1/n instead of the minimum-cost
  solve, named in the log, with another set of flips, and still even boundaries (all-quad).
"""
import os
import re

import qftest
from qftest import check, gmsh

MODEL = os.path.join(qftest.BENCHMARKS, "step", "mambo_s34.step")


def numbers(log):
    """The run's figures from quadflow's log lines."""
    def last(pattern):
        found = re.findall(pattern, log)
        return found[-1] if found else None
    quads, triangles = last(r"Quadflow: \d+ surfaces? \(.*\), (\d+) quads, (\d+) triangles")
    return {
        "quads": int(quads), "triangles": int(triangles),
        "fallbacks": int(last(r"(\d+) surfaces needed a fallback")),
        "patches": int(last(r"smoothing: (\d+) patches")),
        # no patterns line with Mesh.QuadflowPatterns 0
        "patterns": int(last(r"patterns: (\d+) of \d+ disk surfaces") or 0),
        "parity": last(r"Quadflow: parity \(([^)]*)\)"),
        "flips": int(last(r"(\d+) parity flips")),
    }


def cli(*settings):
    args = [MODEL, "-2", "-algo", "quadflow", "-o", os.path.join(qftest.OUT, "options.msh")]
    for name, value in settings:
        args += ["-setnumber", name, str(value)]
    rc, log = qftest.run_gmsh(args)
    check(rc == 0, "%s: gmsh exits with 0 (got %d)" % (settings or "defaults", rc))
    return numbers(log)


def api(name, value):
    """The mesh generated through the API with one option set before generate(2)."""
    log_path = os.path.join(qftest.OUT, "options-api.log")
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.logger.start()
    gmsh.open(MODEL)
    gmsh.option.setString("Mesh.Algorithm", "quadflow")
    gmsh.option.setNumber(name, value)
    gmsh.model.mesh.generate(2)
    log = "\n".join(gmsh.logger.get())
    nodes = len(gmsh.model.mesh.getNodes()[0])
    gmsh.logger.stop()
    gmsh.finalize()
    with open(log_path, "w") as f:
        f.write(log)
    return numbers(log), nodes


default = cli()
print("defaults: %s" % default)
check(default["triangles"] == 0, "defaults: all-quad")

no_finish = cli(("Mesh.QuadflowAllQuad", 0))
check(no_finish["triangles"] > 0, "Mesh.QuadflowAllQuad 0: triangles stay (%d)"
      % no_finish["triangles"])

smoothed, nodes_smoothed = api("Mesh.QuadflowSmoothing", 1)
unsmoothed, nodes_unsmoothed = api("Mesh.QuadflowSmoothing", 0)
check(smoothed["patches"] > 0 and unsmoothed["patches"] == 0,
      "Mesh.QuadflowSmoothing in generate(): %d patches with 1, %d with 0"
      % (smoothed["patches"], unsmoothed["patches"]))
check(smoothed != unsmoothed, "Mesh.QuadflowSmoothing in generate(): another mesh with 0")

eager = cli(("Mesh.QuadflowPatternQuality", 0))
strict = cli(("Mesh.QuadflowPatternQuality", 1.01))
check(eager["patterns"] > default["patterns"] > strict["patterns"],
      "Mesh.QuadflowPatternQuality: surfaces kept with a pattern at 0, 0.5, 1.01: %d > %d > %d"
      % (eager["patterns"], default["patterns"], strict["patterns"]))

# patterns off on both sides: a held pattern (below Mesh.QuadflowPatternQuality, or a layout
# that competes, hex6 on one of mambo_s34's faces) sends its surface down the chain whatever
# this option says (30 surfaces with a fallback at 0 and at 0.3 with patterns on, dc536ef)
lenient = cli(("Mesh.QuadflowPatterns", 0))
demanding = cli(("Mesh.QuadflowPatterns", 0), ("Mesh.QuadflowMinQuality", 0.3))
check(demanding["fallbacks"] > lenient["fallbacks"],
      "Mesh.QuadflowMinQuality 0.3: more surfaces need a fallback, patterns off (%d, %d with 0)"
      % (demanding["fallbacks"], lenient["fallbacks"]))

seed = cli(("Mesh.QuadflowParity", 2))
check(seed["parity"] == "seed's elimination" and default["parity"] == "minimum cost",
      "Mesh.QuadflowParity 2: the log names the seed's elimination (got '%s', default '%s')"
      % (seed["parity"], default["parity"]))
check(seed["flips"] != default["flips"] and seed["triangles"] == 0,
      "Mesh.QuadflowParity 2: other flips (%d, %d minimum cost), still all-quad (%d triangles)"
      % (seed["flips"], default["flips"], seed["triangles"]))
qftest.finish()
