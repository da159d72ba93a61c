"""Gmsh's own test suite against this patched build, then quadflow on the same inputs.

    test_gmsh_suite.py gmsh       every .geo file that Gmsh's ENABLE_TESTS runs (tutorials/,
                                  examples/, benchmarks/?d/, benchmarks/extrude/,
                                  benchmarks/occ/; its filter drops OpenCASCADE and METIS
                                  files from builds without them, and this one has both),
                                  with its arguments (-3 -nopopup): each must exit 0, as
                                  with unpatched Gmsh
    test_gmsh_suite.py quadflow [REGEX]  (REGEX: only the files whose path matches)
                                  the .geo files of tutorials/ and examples/ with
                                  -2 -algo quadflow: where Gmsh's default 2D algorithm exits 0
                                  with no error, quadflow must too, and every surface quadflow
                                  meshes must be all-quad, except those its log names as kept
                                  with triangles by the user's settings, and every surface
                                  that Gmsh's default algorithm meshes must have elements

Each file runs in a folder of its own (some write files next to their output); two at a time.
The files that fail with unpatched Gmsh too are skipped by name in SKIPPED, with the reason.
"""
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys

import qftest
from qftest import check

SOURCE = os.path.dirname(qftest.BENCHMARKS)
TIMEOUT = 600
WORKERS = 2
# Debian's 4.13.1+ds1 source has no contrib/Netgen, so Gmsh built from it, patched or not, has
# no 3D Frontal algorithm: "Frontal algorithm requires Netgen" (meshGRegionNetgen.cpp), exit 1
NO_NETGEN = ("Mesh.Algorithm3D = 4 (Frontal) needs Netgen, which Debian's 4.13.1+ds1 source "
             "does not ship: unpatched Gmsh built from it fails the same way")
SKIPPED = {name: NO_NETGEN for name in [
    "benchmarks/3d/PHX.geo", "benchmarks/3d/periodic_unstructured.geo",
    "benchmarks/3d/sphere_layer_netgen.geo", "benchmarks/extrude/sphere_boundary_layer.geo"]}

# the folders and patterns of Gmsh 4.13.1's CMakeLists.txt (ENABLE_TESTS, GLOB_RECURSE)
GMSH_SUITE = ["tutorials", "examples", "benchmarks/1d", "benchmarks/2d", "benchmarks/3d",
              "benchmarks/extrude", "benchmarks/occ"]
QUADFLOW_SUITE = ["tutorials", "examples"]


def geo_files(folders):
    """The .geo files under the folders (those whose path matches argv[2], if given)."""
    only = re.compile(sys.argv[2] if len(sys.argv) > 2 else "")
    found = []
    for folder in folders:
        for root, _, names in os.walk(os.path.join(SOURCE, folder)):
            found += [os.path.join(root, n) for n in names
                      if n.endswith(".geo") and only.search(os.path.join(root, n))]
    return sorted(found)


def run(path, args, tag):
    """Runs gmsh on one file in a fresh folder; returns (exit code, log, the folder)."""
    rel = os.path.relpath(path, SOURCE)
    folder = os.path.join(qftest.OUT, "suite-" + tag, rel.replace("/", "_"))
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    try:
        p = subprocess.run([qftest.GMSH_EXE, path] + args, cwd=folder, stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           errors="replace", timeout=TIMEOUT)
        return p.returncode, p.stdout, folder
    except subprocess.TimeoutExpired as e:
        return "timeout", (e.stdout or b"").decode(errors="replace"), folder


def error_lines(log):
    return [l for l in log.splitlines() if l.startswith("Error")]


def in_parallel(function, items):
    with concurrent.futures.ThreadPoolExecutor(WORKERS) as pool:
        return list(pool.map(function, items))


def gmsh_suite():
    files = geo_files(GMSH_SUITE)
    results = in_parallel(lambda f: run(f, ["-3", "-nopopup", "-o", "tmp.msh"], "gmsh"), files)
    failed = 0
    for path, (rc, log, _) in zip(files, results):
        rel = os.path.relpath(path, SOURCE)
        if rel in SKIPPED:
            print("skip: %s: %s" % (rel, SKIPPED[rel]))
            continue
        if rc != 0:
            failed += 1
            print("\n".join(error_lines(log)[:3]))
        check(rc == 0, "%s: gmsh -3 exits 0 (got %s)" % (rel, rc))
    print("Gmsh's suite: %d files, %d failed, %d skipped" % (len(files), failed, len(SKIPPED)))


def kept_triangles_by_settings(log):
    """The surfaces quadflow's log names as keeping triangles because of the user's settings
    ("Quadflow: 3 surfaces keep triangles as the user's settings ask: 1 (discrete, no
    parametrization); 62, 66 (extruded)")."""
    tags = set()
    for line in log.splitlines():
        m = re.search(r"Quadflow: \d+ surfaces? keeps? triangles as the user's settings ask: "
                      r"(.*)", line)
        if m:
            tags |= {int(t) for t in re.findall(r"\d+", re.sub(r"\([^)]*\)", "", m.group(1)))}
    return tags


def elements_per_surface(mesh):
    """{surface tag: (elements, triangles)} of a mesh file."""
    qftest.gmsh.initialize(readConfigFiles=False)
    qftest.gmsh.option.setNumber("General.Terminal", 0)
    qftest.gmsh.open(mesh)
    counts = {}
    for dim, tag in qftest.gmsh.model.getEntities(2):
        if len(qftest.gmsh.model.getPartitions(dim, tag)):
            continue  # a partition's surface (tutorials/t21.geo): made from the mesh
        types, elements, _ = qftest.gmsh.model.mesh.getElements(dim, tag)
        by_type = {t: len(e) for t, e in zip(types, elements)}
        counts[tag] = (sum(by_type.values()), by_type.get(qftest.MSH_TRI_3, 0))
    qftest.gmsh.finalize()
    return counts


# What quadflow does not do yet on these files, each checked to fail still (a fix shows as a
# failure here, to be moved out of this list); none today
KNOWN_FAILURES = {}


def quadflow_suite():
    files = geo_files(QUADFLOW_SUITE)
    # -save_all: the elements of every surface, not only those of physical groups
    args = ["-2", "-nopopup", "-save_all", "-o", "out.msh"]
    default = in_parallel(lambda f: run(f, args, "default"), files)
    ours = in_parallel(lambda f: run(f, ["-algo", "quadflow"] + args, "quadflow"), files)
    clean = checked = all_quad = 0
    for path, (rc0, log0, folder0), (rc, log, folder) in zip(files, default, ours):
        rel = os.path.relpath(path, SOURCE)
        if rc0 != 0 or error_lines(log0):
            print("skip: %s: Gmsh's default algorithm exits %s with %d error lines"
                  % (rel, rc0, len(error_lines(log0))))
            continue
        errors = error_lines(log)
        print("\n".join(errors[:3]))
        ok = rc == 0 and not errors
        clean += ok
        check(ok, "%s: -algo quadflow exits 0 with no error line (got %s, %d errors)"
              % (rel, rc, len(errors)))
        mesh, mesh0 = os.path.join(folder, "out.msh"), os.path.join(folder0, "out.msh")
        if rc != 0 or "Quadflow:" not in log or not os.path.exists(mesh):
            continue  # nothing of quadflow's to check (the file chose its own algorithm)
        checked += 1
        print("\n".join(l for l in log.splitlines() if "keep triangles" in l
                        or "keeps triangles" in l))
        allowed = kept_triangles_by_settings(log)
        counts = elements_per_surface(mesh)
        wrong = {t: n for t, (_, n) in counts.items() if n and t not in allowed}
        all_quad += not wrong
        check(not wrong, "%s: all-quad but for the surfaces the log names (%s); triangles on "
              "%s" % (rel, sorted(allowed), wrong))
        reference = elements_per_surface(mesh0) if os.path.exists(mesh0) else {}
        lost = sorted(t for t, (n, _) in reference.items() if n and not counts.get(t, (0, 0))[0])
        if rel in KNOWN_FAILURES:
            check(bool(lost), "%s: still a known failure (%s)" % (rel, KNOWN_FAILURES[rel]))
            continue
        check(not lost, "%s: every surface Gmsh's default meshes has elements (none on %s)"
              % (rel, lost))
    print("quadflow on Gmsh's tutorials and examples: %d files, %d exit 0 without error; of "
          "the %d where quadflow meshed, %d all-quad where the settings allow"
          % (len(files), clean, checked, all_quad))


if __name__ == "__main__":
    {"gmsh": gmsh_suite, "quadflow": quadflow_suite}[sys.argv[1]]()
    qftest.finish()
