#!/usr/bin/env bash
# ctest: `cmake --install` of this build, used as a user would use it, from another folder and
# with a clean environment (nothing of the build on any path):
#  1. prefix ~/.local of a home inside the build folder (what scripts/setup.sh does for a user
#     who is not root): `gmsh` found on the PATH, `-info` naming this commit, a CAD model meshed
#     with -algo quadflow, `import gmsh` with no PYTHONPATH, the C++ example built and run
#     against the installed headers and library;
#  2. prefix /usr/local under DESTDIR (what it does for root): Gmsh's layout, gmsh.py in
#     Debian's local site folder, and not one file written outside DESTDIR.
#
#   bash test_install.sh BUILD_DIR SOURCE_DIR MODEL QUADFLOW_VERSION
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
model=$(realpath "$3")
version=$4
here=$(dirname "$(realpath "$0")")
work=$build/install-test
rm -rf "$work"
mkdir -p "$work/home" "$work/elsewhere"
python=$(python3 -c 'import sys; print(sys.executable)')
commit=$(git -C "$source" describe --always --dirty --abbrev=12 2>/dev/null || echo unknown)
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# 1. a user's install
home=$work/home
prefix=$home/.local
HOME=$home cmake --install "$build" --prefix "$prefix" > "$work/user-install.log"
for f in bin/gmsh lib/libgmsh.so lib/libgmsh.so.4.13 include/gmsh.h include/gmshc.h \
         include/gmsh.h_cwrap share/man/man1/gmsh.1 share/doc/quadflow-gmsh/README.md \
         share/doc/quadflow-gmsh/LICENSE share/doc/quadflow-gmsh/LICENSE.txt; do
  [ -e "$prefix/$f" ] || fail "$prefix/$f not installed"
done
clean() { env -i HOME="$home" PATH="$prefix/bin:/usr/bin:/bin" LANG=C.UTF-8 "$@"; }
cd "$work/elsewhere"
found=$(clean sh -c 'command -v gmsh')
[ "$found" = "$prefix/bin/gmsh" ] || fail "gmsh on the PATH is '$found', not $prefix/bin/gmsh"
clean gmsh -info > info.txt
grep -Fx "Quadflow      : $version (commit $commit)" info.txt ||
  fail "gmsh -info does not name quadflow $version, commit $commit: $(cat info.txt)"
clean gmsh "$model" -2 -algo quadflow -o model.msh > gmsh.log 2>&1 ||
  fail "the installed gmsh failed on $model: $(tail -5 gmsh.log)"
# import gmsh from the user's site folder, which Python searches by itself
clean "$python" "$here/check_mesh.py" model.msh "$prefix"
# the README's C++ example against the installed headers and library
clean g++ -std=c++17 -O1 "$source/examples/mesh_step.cpp" -I"$prefix/include" \
  -L"$prefix/lib" -lgmsh -Wl,-rpath,"$prefix/lib" -o mesh_step
ldd ./mesh_step | grep -F "$prefix/lib/libgmsh.so.4.13" ||
  fail "the example does not load the installed library: $(ldd ./mesh_step | grep gmsh)"
clean ./mesh_step "$model" > example.txt 2>&1 || fail "the example failed: $(tail -5 example.txt)"
grep -E "^algorithm 13 \(quadflow\): [1-9][0-9]* quads, 0 triangles, min SICN 0\.[0-9]+" example.txt ||
  fail "the example printed: $(tail -3 example.txt)"

# 2. root's install, under DESTDIR
root=$work/root
DESTDIR=$root cmake --install "$build" --prefix /usr/local > "$work/root-install.log"
outside=$(grep -E "^-- (Installing|Up-to-date): " "$work/root-install.log" |
          sed -E 's/^-- [A-Za-z-]+: //' | grep -v "^$root/usr/local/" || true)
[ -z "$outside" ] || fail "files installed outside DESTDIR: $outside"
site=$(/usr/bin/python3 -c 'import sys; print("python%d.%d" % sys.version_info[:2])')
for f in bin/gmsh lib/libgmsh.so.4.13 include/gmsh.h "lib/$site/dist-packages/gmsh.py"; do
  [ -e "$root/usr/local/$f" ] || fail "/usr/local/$f not installed under DESTDIR"
done
env -i HOME="$home" PATH=/usr/bin:/bin PYTHONPATH="$root/usr/local/lib/$site/dist-packages" \
  "$python" "$here/check_mesh.py" model.msh "$root/usr/local"
echo "test_install: both installs work"
