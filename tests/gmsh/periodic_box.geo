// A box whose x = 1 face is a periodic copy of its x = 0 face (OpenCASCADE): the copies'
// curves follow their masters, which the parity pass treats as one variable each.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 0.7, 0.45};
Mesh.MeshSizeMax = 0.11;
Periodic Surface{2} = {1} Translate{1, 0, 0};
Mesh.Algorithm = 13;
