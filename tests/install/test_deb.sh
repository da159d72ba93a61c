#!/usr/bin/env bash
# ctest: the Debian package, made as its one command (`cmake --build BUILD --target deb`) does,
# checked as a reviewer would: its control fields (dpkg-deb -f), its files (dpkg-deb -c), then
# extracted into a folder and run there on a CAD model with -algo quadflow, with a clean
# environment; lintian, where it is installed, reports no error.
#
#   bash test_deb.sh BUILD_DIR MODEL QUADFLOW_VERSION
set -euo pipefail
build=$(realpath "$1")
model=$(realpath "$2")
version=4.13.1+quadflow$3
here=$(dirname "$(realpath "$0")")
work=$build/deb-test
rm -rf "$work" "$build/package"
mkdir -p "$work"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# what `cmake --build BUILD --target deb` runs after the build, without building: other tests
# run this build's gmsh meanwhile
(cd "$build" && cpack --config CPackConfig.cmake) > "$work/cpack.log" 2>&1 ||
  fail "the package was not built: $(tail -20 "$work/cpack.log")"
deb=$build/package/quadflow-gmsh_${version}_$(dpkg --print-architecture).deb
[ -f "$deb" ] || fail "no $deb; made: $(ls "$build/package")"

field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = quadflow-gmsh ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version: $(field Version), not $version"
field Maintainer | grep -Eq '^[^<]+ <[^@ ]+@[^> ]+>$' || fail "Maintainer: $(field Maintainer)"
# Depends from dpkg-shlibdeps: the OpenCASCADE, FLTK and C libraries gmsh links to
for lib in 'libc6 (>= ' libocct-foundation-7.6 libocct-data-exchange-7.6 libfltk1.3 libstdc++6; do
  field Depends | grep -Fq "$lib" || fail "Depends has no $lib: $(field Depends)"
done
for pkg in gmsh python3-gmsh libgmsh4.13 libgmsh-dev; do
  for f in Conflicts Replaces Provides; do
    field "$f" | tr ',' '\n' | sed -E 's/^ +//; s/ .*//' | grep -Fxq "$pkg" ||
      fail "$f does not name $pkg: $(field "$f")"
  done
done

dpkg-deb -c "$deb" | awk '{print $6}' > "$work/files.txt"
for f in ./usr/bin/gmsh ./usr/lib/libgmsh.so.4.13.1 ./usr/lib/python3/dist-packages/gmsh.py \
         ./usr/include/gmsh.h ./usr/include/gmshc.h ./usr/share/man/man1/gmsh.1.gz \
         ./usr/share/doc/quadflow-gmsh/copyright ./usr/share/doc/quadflow-gmsh/changelog.gz; do
  grep -Fxq "$f" "$work/files.txt" || fail "the package has no $f"
done
stray=$(grep -v -E '^\./(usr/.*)?$' "$work/files.txt" || true)
[ -z "$stray" ] || fail "files outside /usr: $stray"
! grep -q '^\./usr/local' "$work/files.txt" || fail "files under /usr/local"
! grep -Fq "$build" "$work/files.txt" || fail "files named after the build folder"

root=$work/root
dpkg-deb -x "$deb" "$root"
for elf in "$root/usr/bin/gmsh" "$root/usr/lib/libgmsh.so.4.13.1"; do
  runpath=$(readelf -d "$elf" | sed -nE 's/.*(RPATH|RUNPATH).*\[(.*)\]/\2/p')
  [ "$runpath" = '$ORIGIN/../lib' ] || fail "$elf searches '$runpath' for libraries"
done
cd "$work"
clean() { env -i HOME="$work" PATH=/usr/bin:/bin LANG=C.UTF-8 "$@"; }
clean "$root/usr/bin/gmsh" -info | grep -E "^Quadflow +: ${3//./\\.} \(commit " ||
  fail "the packaged gmsh -info names no quadflow $3"
clean "$root/usr/bin/gmsh" "$model" -2 -algo quadflow -o model.msh > gmsh.log 2>&1 ||
  fail "the packaged gmsh failed on $model: $(tail -5 gmsh.log)"
clean PYTHONPATH="$root/usr/lib/python3/dist-packages" \
  "$(python3 -c 'import sys; print(sys.executable)')" "$here/check_mesh.py" model.msh "$root"

if command -v lintian > /dev/null; then
  # lintian refuses nothing as root but says so on stderr
  lintian --tag-display-limit 0 "$deb" > lintian.txt 2> lintian.err || true
  cat lintian.txt
  ! grep -q '^E: ' lintian.txt || fail "lintian reports errors"
else
  echo "test_deb: lintian is not installed; its check was not run"
fi
echo "test_deb: $deb checked"
