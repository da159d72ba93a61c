#!/usr/bin/env bash
# On a fresh Debian 12 machine: installs what is missing, builds Gmsh 4.13.1 with quadflow
# compiled in, installs it (`gmsh` on the PATH, `import gmsh` in Python, the C++ headers and
# library), and meshes a real CAD model from the Gmsh source (MAMBO's s34) with quadflow.
#
#   bash scripts/setup.sh [BUILD_DIR]      (default: build)
#
# The prefix: /usr/local when run as root, ~/.local otherwise; QUADFLOW_PREFIX=<folder> for
# another one (`cmake --install BUILD_DIR --prefix <folder>` does the same later).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
if [ -n "${QUADFLOW_PREFIX:-}" ]; then
  prefix=$QUADFLOW_PREFIX
elif [ "$(id -u)" -eq 0 ]; then
  prefix=/usr/local
else
  prefix=$HOME/.local
fi

bash scripts/build.sh "$build"
echo "setup: installing into $prefix (another prefix: QUADFLOW_PREFIX=<folder> bash $0)"
cmake --install "$build" --prefix "$prefix" | { grep -v -E "^-- (Installing|Up-to-date): " || true; }

# the installed gmsh, as the design card uses it
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) echo "setup: $prefix/bin is not on your PATH; add it: export PATH=\"$prefix/bin:\$PATH\""
     export PATH="$prefix/bin:$PATH" ;;
esac
found=$(command -v gmsh)
if [ "$found" != "$prefix/bin/gmsh" ]; then
  echo "setup: warning: 'gmsh' on your PATH is $found, not quadflow's $prefix/bin/gmsh"
fi
model="$build/gmsh-4.13.1/benchmarks/step/mambo_s34.step"
"$prefix/bin/gmsh" "$model" -2 -algo quadflow -o mambo_s34.msh
"$prefix/bin/gmsh" -info | grep "^Quadflow"
# gmsh.py went where the prefix's Python looks (cmake/python_site_dir.py). A python3 first on
# the PATH that looks elsewhere (pyenv's, a virtual environment) is told of it by a .pth file
# in its own site folder, so that `python3 -c "import gmsh"` works from any folder.
if ! (cd /tmp && python3 -c "import gmsh" 2> /dev/null); then
  read -r relative _ < <(python3 cmake/python_site_dir.py "$prefix")
  own_site=$(python3 -c 'import sysconfig; print(sysconfig.get_path("purelib"))')
  if [ -w "$own_site" ]; then
    echo "$prefix/$relative" > "$own_site/quadflow-gmsh.pth"
    echo "setup: $(command -v python3) does not search $prefix/$relative: wrote" \
         "$own_site/quadflow-gmsh.pth, which adds it (delete the file to undo)"
  fi
fi
if (cd /tmp && python3 -c "import gmsh" 2> /dev/null); then
  echo "setup: python3 imports gmsh from $(cd /tmp && python3 -c 'import gmsh; print(gmsh.__file__)')"
else
  echo "setup: warning: $(command -v python3) does not find gmsh.py; use" \
       "PYTHONPATH=$prefix/${relative:-lib/python3/dist-packages}"
fi
# its structure: how many interior nodes are not of valence 4
if (cd /tmp && python3 -c "import gmsh" 2> /dev/null); then
  python3 benchmarks/structure.py mambo_s34.msh | sed 's/^/setup: /'
fi
echo "setup: wrote mambo_s34.msh; run gmsh mambo_s34.msh to look at it"
