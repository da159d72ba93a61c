// Meshes a STEP file with quadflow, chosen by name, and prints the statistics.
//
//   build/gmsh-build/quadflow_example_mesh_step model.step
#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "gmsh.h"

int main(int argc, char **argv)
{
  if(argc < 2) {
    std::fprintf(stderr, "usage: %s model.step\n", argv[0]);
    return 1;
  }
  gmsh::initialize();
  gmsh::open(argv[1]);
  gmsh::option::setString("Mesh.Algorithm", "quadflow"); // or setNumber(..., 13)
  gmsh::model::mesh::generate(2);

  std::vector<std::size_t> quads, triangles, nodes;
  gmsh::model::mesh::getElementsByType(3, quads, nodes);
  gmsh::model::mesh::getElementsByType(2, triangles, nodes);
  std::vector<std::size_t> all(quads);
  all.insert(all.end(), triangles.begin(), triangles.end());
  std::vector<double> sicn;
  gmsh::model::mesh::getElementQualities(all, sicn, "minSICN");

  double algorithm = 0;
  std::string name;
  gmsh::option::getNumber("Mesh.Algorithm", algorithm);
  gmsh::option::getString("Mesh.Algorithm", name);
  const double minSICN = sicn.empty() ? 0. : *std::min_element(sicn.begin(), sicn.end());
  const double meanSICN =
    sicn.empty() ? 0. : std::accumulate(sicn.begin(), sicn.end(), 0.) / sicn.size();
  std::printf("algorithm %g (%s): %zu quads, %zu triangles, min SICN %.3f, mean SICN %.3f\n",
              algorithm, name.c_str(), quads.size(), triangles.size(), minSICN, meanSICN);
  gmsh::finalize();
  return 0;
}
