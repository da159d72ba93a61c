// quadflow's rows of Gmsh's MeshOptions_String[] table (included by DefaultOptions.h)
  { 0, "Algorithm" , opt_mesh_algo2d_name , "" ,
    "2D mesh algorithm by name, as -algo spells it (meshadapt, auto, initial2d, del2d, "
    "front2d, bamg, delquad, pack, quadqs, quadflow; case does not matter): the same "
    "option as the number Mesh.Algorithm, e.g. Mesh.Algorithm = \"quadflow\" sets it "
    "to 13" },
