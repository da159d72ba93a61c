#!/usr/bin/env python3
"""Prints the structure of written meshes: quads, triangles, interior nodes and, of them, the
irregular vertices (valence other than 4: 3, 5, other), and the minimum and mean SICN, as
compare.py measures them.

  python3 benchmarks/structure.py MESH.msh ...

gmsh.py must be importable (setup.sh installs it; or PYTHONPATH=build/gmsh-build).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare  # noqa: E402


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    import gmsh
    for msh in sys.argv[1:]:
        m, _ = compare.measure(gmsh, msh)
        print("%s: %d quads, %d triangles; %d of %d interior nodes irregular (%.1f%%: %d of "
              "valence 3, %d of 5, %d other); SICN min %.3f, mean %.3f" % (
                  msh, m["quads"], m["triangles"], m["n_irregular"], m["n_interior"],
                  100. * m["n_irregular"] / max(m["n_interior"], 1), m["n_val3"], m["n_val5"],
                  m["n_val_other"], m["sicn_min"], m["sicn_avg"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
