// quadflow's rows of Gmsh's MeshOptions_Number[] table (included by DefaultOptions.h)
  { F|O, "QuadflowMinQuality" , opt_mesh_quadflow_min_quality , 0. ,
    "QuadFlow (Mesh.Algorithm = 13): a surface mesh is kept only if the minimum SICN "
    "quality of its elements is above this value (and above 1e-6, below which an element "
    "is degenerate); otherwise the next method of the "
    "fallback chain is tried (PoP + Blossom, Frontal-Delaunay + Blossom, Frontal-Delaunay "
    "triangles, each followed by quadflow's triangle-free finish and smoothing)" },
  { F|O, "QuadflowParity" , opt_mesh_quadflow_parity , 1. ,
    "QuadFlow: how the boundary of every QuadFlow surface is made even before 2D meshing "
    "(0: not at all, 1: minimum-cost curve changes, 2: the seed's elimination with "
    "weights 1/n, 3: every curve even)" },
  { F|O, "QuadflowAllQuad" , opt_mesh_quadflow_all_quad , 1. ,
    "QuadFlow: turn the triangles a method leaves into quads (pairs of triangles joined "
    "along paths of quads, keeping every boundary node), so that a surface with an even "
    "boundary ends all-quad (0: keep the triangles)" },
  { F|O, "QuadflowSmoothing" , opt_mesh_quadflow_smoothing , 1. ,
    "QuadFlow: smooth each surface mesh with quadflow's foldover-free Winslow smoother, "
    "on near-planar patches of the CAD surface (0: off)" },
  { F|O, "QuadflowPolish" , opt_mesh_quadflow_polish , 1. ,
    "QuadFlow: after smoothing, move the interior nodes of each element of SICN below 0.5, "
    "worst first and one node at a time, to where the smallest SICN around the node is "
    "largest; a move is kept only if it raises that smallest SICN, so the minimum never "
    "falls (0: off)" },
  { F|O, "QuadflowPatterns" , opt_mesh_quadflow_patterns , 1. ,
    "QuadFlow: mesh disk-like surfaces with at most 5 convex corners by a quad pattern of "
    "quadflow's catalogue when their side counts allow one (0: never, every surface goes to "
    "Packing of Parallelograms)" },
  { F|O, "QuadflowPatternQuality" , opt_mesh_quadflow_pattern_quality , 0.5 ,
    "QuadFlow: a pattern mesh (after smoothing) whose minimum SICN reaches this value is kept "
    "without trying Packing of Parallelograms; below it, both are made and the better kept "
    "(valid first, then fewer triangles, then the higher minimum SICN)" },
  { F|O, "QuadflowTimeBudget" , opt_mesh_quadflow_time_budget , 120. ,
    "QuadFlow: seconds one surface may take (0: no limit); once spent, the surface keeps the "
    "best valid mesh it has, no further method of the fallback chain is tried, and the "
    "triangle-free finish and the smoother stop where they are (a method of Gmsh that is "
    "running is not interrupted); its cavity remeshing gets as much again" },
  { F|O, "QuadflowModelTimeBudget" , opt_mesh_quadflow_model_time_budget , 600. ,
    "QuadFlow: seconds the surfaces of a model may take together, from the parity pass to "
    "the end of cavity remeshing (0: no limit); once spent, each surface still to mesh keeps "
    "the first valid mesh of its fallback chain, unfinished, and cavity remeshing stops, "
    "with one warning naming them (a method of Gmsh that is running is not interrupted)" },
  { F|O, "QuadflowTopology" , opt_mesh_quadflow_topology , 1. ,
    "QuadFlow: on each all-quad surface with interior irregular vertices (whole-face "
    "pattern meshes too), remesh cavities of its mesh around them (Gmsh's cavity "
    "remeshing, as the last stage of the quasi-structured quad algorithm does), keeping the "
    "irregular vertices at the guiding cross field's singularities; the result is kept only "
    "if it has fewer interior irregular vertices and is valid, the model's minimum SICN at "
    "most 0.02 lower and its mean SICN at most Mesh.QuadflowTopologyMeanLoss lower (0: off)" },
  { F|O, "QuadflowTopologyMeanLoss" , opt_mesh_quadflow_topology_mean_loss , 0.01 ,
    "QuadFlow: how much lower the model's mean SICN may end after cavity remeshing "
    "(Mesh.QuadflowTopology) than before it: the surfaces' changes are made, most irregular "
    "vertices removed per unit of mean SICN lost first, while the mean stays above that (0: "
    "only changes that keep the mean; a structured mesh trades a little of its mean SICN, "
    "the shape freedom of irregular vertices, for its rows of quads)" },
  { F|O, "QuadflowSubdivide" , opt_mesh_quadflow_subdivide , 0. ,
    "QuadFlow: mesh the curves and surfaces at twice the mesh size (Mesh.MeshSizeFactor "
    "doubled while they are meshed), then split every quad into four, new nodes on the CAD "
    "(straight with Mesh.SecondOrderLinear), and smooth, as the quasi-structured quad "
    "algorithm does: fewer irregular vertices per quad, in less time, for a lower SICN on "
    "curved and thin surfaces meshed coarse; a surface the split leaves invalid or with a "
    "minimum SICN more than 0.02 below its coarse mesh's, and those left below SICN 0.4 (the "
    "worst first, within a tenth of the quads), is meshed again at the mesh size from its "
    "split curves and keeps the better mesh (for a surface below 0.4 only with no more "
    "irregular vertices; the model is meshed again without the "
    "split only where that leaves a surface invalid). Only when quadflow meshes every "
    "surface (none transfinite, extruded, discrete or in a compound) and the curves are "
    "meshed in the same call (0: off)" },
  { F|O, "QuadflowUnmeshedError" , opt_mesh_quadflow_unmeshed_error , 1. ,
    "QuadFlow: a surface left without any element once every method of the fallback chain "
    "and the curve splits have failed on it is an error, named, and gmsh exits with 1 (0: "
    "a warning naming it; the rest of the mesh is kept and written, and gmsh exits with 0)" },
