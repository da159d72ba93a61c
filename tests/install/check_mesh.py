"""Reads a mesh with the gmsh module this Python finds, and checks that the module and the
library it loaded are those of an install, and that the mesh is all-quad and valid.

    python3 check_mesh.py MESH ROOT     (ROOT: the folder both must lie under)
"""
import os
import re
import sys

import gmsh

MESH, ROOT = sys.argv[1], os.path.realpath(sys.argv[2])


def under_root(path):
    return os.path.commonpath([os.path.realpath(path), ROOT]) == ROOT


def loaded_libgmsh():
    with open("/proc/self/maps") as maps:
        paths = {line.split()[-1] for line in maps if "libgmsh.so" in line}
    if len(paths) != 1:
        sys.exit("FAIL: %d libgmsh libraries loaded: %s" % (len(paths), sorted(paths)))
    return paths.pop()


def main():
    if not under_root(gmsh.__file__):
        sys.exit("FAIL: gmsh.py from %s, not from under %s" % (gmsh.__file__, ROOT))
    library = loaded_libgmsh()
    if not under_root(library):
        sys.exit("FAIL: libgmsh loaded from %s, not from under %s" % (library, ROOT))
    gmsh.initialize(["check_mesh", "-v", "2"])
    build_info = gmsh.option.getString("General.BuildInfo")
    gmsh.open(MESH)
    quads = gmsh.model.mesh.getElementsByType(3)[0]
    triangles = gmsh.model.mesh.getElementsByType(2)[0]
    sicn = gmsh.model.mesh.getElementQualities(list(quads), "minSICN") if len(quads) else []
    gmsh.finalize()
    print("gmsh.py %s, %s; %d quads, %d triangles, min SICN %.3f"
          % (gmsh.__file__, library, len(quads), len(triangles), min(sicn, default=0.0)))
    if not re.search(r"Quadflow *: [0-9]", build_info):
        sys.exit("FAIL: the library's build information names no quadflow: " + build_info)
    if len(quads) == 0 or len(triangles) != 0:
        sys.exit("FAIL: not an all-quad mesh")
    if min(sicn) <= 0.0:
        sys.exit("FAIL: an inverted or degenerate quad (min SICN %.3f)" % min(sicn))


if __name__ == "__main__":
    main()
