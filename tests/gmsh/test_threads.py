"""The same mesh with 1 and 2 threads (-nt 1, -nt 2), on models quadflow meshes without
Packing of Parallelograms (every surface a pattern, a tube grid or sectors: no guiding field).

Models with PoP surfaces are not held to this: their meshes differ even between two runs with
one thread. With address randomization off (`setarch -R`) two one-thread runs of mambo_s34 gave
byte-identical files, so something on Gmsh's path through the guiding field and PoP depends on
memory addresses (not found yet); with two threads the guiding field's background mesh is also
made and numbered in parallel. This test prints the two node counts of mambo_s34 for the
record.

usage: test_threads.py MODEL... (relative to the Gmsh source's benchmarks/ folder)
"""
import filecmp
import os
import re
import sys

import qftest
from qftest import check


def mesh(model, threads):
    name = os.path.basename(model).split(".")[0]
    out = os.path.join(qftest.OUT, "%s-nt%d.msh" % (name, threads))
    if os.path.exists(out):
        os.remove(out)
    rc, log = qftest.run_gmsh([os.path.join(qftest.BENCHMARKS, model), "-2", "-algo",
                               "quadflow", "-nt", str(threads), "-o", out])
    check(rc == 0, "%s -nt %d: gmsh exits with 0 (got %d)" % (name, threads, rc))
    return out, log


for model in sys.argv[1:]:
    one, log = mesh(model, 1)
    two, _ = mesh(model, 2)
    check("no guiding field" in log,
          "%s: every surface looks fit for a pattern (no guiding field, no PoP)" % model)
    check(os.path.exists(one) and os.path.exists(two) and filecmp.cmp(one, two, shallow=False),
          "%s: the .msh files of -nt 1 and -nt 2 are identical" % model)

# for the record only (see above)
one, _ = mesh("step/mambo_s34.step", 1)
two, _ = mesh("step/mambo_s34.step", 2)


def nodes(path):
    with open(path) as f:
        text = f.read()
    m = re.search(r"\$Nodes\n\d+ (\d+)", text)
    return int(m.group(1)) if m else -1


print("mambo_s34 (PoP surfaces, not required to match): %d nodes with -nt 1, %d with -nt 2, "
      "identical: %s" % (nodes(one), nodes(two), filecmp.cmp(one, two, shallow=False)))
qftest.finish()
