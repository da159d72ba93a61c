#!/usr/bin/env bash
# Renders a mesh with Gmsh's own OpenGL view under a virtual X server, for README.md.
#
#   bash scripts/render-picture.sh MESH.msh OUT.png [BUILD_DIR]
set -euo pipefail
mesh=$(readlink -f "$1")
out=$(readlink -f "$2")
build=${3:-build}
gmsh="$build/gmsh-build/gmsh"
script=$(mktemp --suffix=.geo)
trap 'rm -f "$script"' EXIT
cat > "$script" <<GEO
Merge "$mesh";
General.GraphicsWidth = 1200;
General.GraphicsHeight = 900;
General.Trackball = 0;
General.RotationX = -60;
General.RotationY = 0;
General.RotationZ = -35;
General.SmallAxes = 0;
General.ShowModuleMenu = 0;
Mesh.SurfaceFaces = 1;
Mesh.SurfaceEdges = 1;
Mesh.Lines = 0;
Mesh.LightTwoSide = 1;
Mesh.Light = 1;
Mesh.Points = 0;
Mesh.ColorCarousel = 0;
Mesh.Color.Quadrangles = {120, 170, 220};
Mesh.Color.Triangles = {230, 120, 90};
Print.Background = 1;
Draw;
Print "$out";
Exit;
GEO
xvfb-run -a -s "-screen 0 1600x1200x24" "$gmsh" "$script"
echo "render-picture: wrote $out"
