// Two OpenCASCADE solids; quadflow meshes only the surfaces named below, Frontal-Delaunay the
// rest (the global Mesh.Algorithm stays at its default, 6).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Cylinder(2) = {2, 0.5, 0, 0, 0, 1, 0.4};
Mesh.MeshSizeMax = 0.1;
MeshAlgorithm Surface{1, 2, 7} = 13;
