"""Bad input at the front door, with quadflow selected: a clear error, a non-zero exit, no
crash (a crash shows as a negative exit code, i.e. a signal)."""
import os

import qftest
from qftest import check


def expect_error(label, args, words):
    rc, log = qftest.run_gmsh(args, timeout=300)
    errors = [l for l in log.splitlines() if "Error" in l]
    print("\n".join(errors[:5]))
    check(rc > 0, "%s: non-zero exit without a crash (got %d)" % (label, rc))
    check(any(all(w.lower() in l.lower() for w in words) for l in errors),
          "%s: an error line naming %s" % (label, words))


out = os.path.join(qftest.OUT, "bad.msh")

expect_error("missing file", [os.path.join(qftest.OUT, "no_such_model.step"), "-2", "-algo",
                              "quadflow", "-o", out], ["no_such_model.step"])

corrupt = os.path.join(qftest.OUT, "corrupt.step")
with open(corrupt, "w") as f:
    f.write("ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('garbage'),'2;1');\nthis is not STEP\n")
expect_error("corrupt STEP", [corrupt, "-2", "-algo", "quadflow", "-o", out], ["corrupt.step"])

truncated = os.path.join(qftest.OUT, "truncated.step")
with open(os.path.join(qftest.BENCHMARKS, "step", "mambo_s34.step")) as f:
    text = f.read()
with open(truncated, "w") as f:
    f.write(text[: len(text) // 3])
expect_error("truncated STEP", [truncated, "-2", "-algo", "quadflow", "-o", out],
             ["truncated.step"])

empty = os.path.join(qftest.OUT, "empty.geo")
with open(empty, "w") as f:
    f.write("// nothing here\n")
expect_error("empty model", [empty, "-2", "-algo", "quadflow", "-o", out],
             ["quadflow", "no surface"])
qftest.finish()
