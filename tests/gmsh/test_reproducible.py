"""The same mesh on every run: Gmsh's Frontal-Delaunay + Blossom recombination (the method of
quadflow's chain for the faces no pattern takes, and PoP + Blossom's second half), run again
and again in fresh processes, writes the same file byte for byte.

Blossom is given, besides the pairs of triangles, an extra edge between the two boundary
triangles at each boundary node; they came in the order of the nodes' memory addresses, which
address randomization changes from run to run, and the matching chose between solutions of
equal cost by that order (patch 0013). On occ_large/simple_plane.brep that gave 3 different
meshes in 4 runs; with the patch, 8 of 8 are the same. quadflow itself is run on the same
model too (it was stable there, but a MAMBO model outside the repository came out two ways
through that surface mesher).

usage: test_reproducible.py MODEL RUNS (MODEL relative to the Gmsh source's benchmarks/)
"""
import os
import sys

import qftest
from qftest import check

model, runs = sys.argv[1], int(sys.argv[2])
name = os.path.basename(model).split(".")[0]
for label, args in [("Frontal-Delaunay + Blossom", ["-algo", "front2d", "-setnumber",
                                                      "Mesh.RecombineAll", "1"]),
                    ("quadflow", ["-algo", "quadflow"])]:
    digests = set()
    for run in range(runs):
        out = os.path.join(qftest.OUT, "%s-reproducible-%d.msh" % (name, run))
        if os.path.exists(out):
            os.remove(out)
        rc, _ = qftest.run_gmsh([os.path.join(qftest.BENCHMARKS, model), "-2", "-nt", "1",
                                 *args, "-o", out])
        check(rc == 0 and os.path.exists(out), "%s, %s, run %d: gmsh exits with 0 and writes "
              "the mesh" % (name, label, run + 1))
        if os.path.exists(out):
            digests.add(qftest.md5(out))
    check(len(digests) == 1, "%s, %s: %d runs write one mesh (%d distinct)"
          % (name, label, runs, len(digests)))
qftest.finish()
