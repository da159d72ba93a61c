"""Meshes a STEP file with quadflow, chosen by name, and prints the statistics.

  PYTHONPATH=build/gmsh-build python3 examples/mesh_step.py model.step
"""
import sys

import gmsh

gmsh.initialize()
gmsh.open(sys.argv[1])
gmsh.option.setString("Mesh.Algorithm", "quadflow")  # the same as setNumber(..., 13)
gmsh.model.mesh.generate(2)

quads = gmsh.model.mesh.getElementsByType(3)[0]
triangles = gmsh.model.mesh.getElementsByType(2)[0]
sicn = gmsh.model.mesh.getElementQualities(list(quads) + list(triangles), "minSICN")
print("algorithm %g (%s): %d quads, %d triangles, min SICN %.3f, mean SICN %.3f" % (
    gmsh.option.getNumber("Mesh.Algorithm"), gmsh.option.getString("Mesh.Algorithm"),
    len(quads), len(triangles), min(sicn), sum(sicn) / len(sicn)))
gmsh.finalize()
