// Tests of include/quadflow/quad_valence.h: interior valences as compare.py counts them.
#include <catch2/catch.hpp>

#include "mesh_fixtures.h"
#include "quadflow/quad_valence.h"

using quadflow::interior_valences;

TEST_CASE("interior_valences: a regular grid has no irregular vertex", "[quad_valence]")
{
  const quadflow::ValenceCounts c = interior_valences(fixtures::quad_grid(4, 3));
  CHECK(c.interior == 3 * 2);
  CHECK(c.irregular() == 0);
}

TEST_CASE("interior_valences: a quad cut in two through a new node gives three irregular "
          "vertices",
          "[quad_valence]")
{
  // a 3 x 3 grid whose middle quad (5, 6, 10, 9) is cut along its diagonal 5 - 10 through a
  // new node 16 into (5, 6, 10, 16) and (5, 16, 10, 9): 5 and 10 get valence 5, 16 has 2
  quadflow::MixedMesh m = fixtures::quad_grid(3, 3);
  const int middle = 4;  // element of the middle quad: (5, 6, 10, 9)
  REQUIRE(m.elements[middle] == (std::array<int, 4>{5, 6, 10, 9}));
  m.points.emplace_back(1.5, 1.5, 0.);
  m.params.emplace_back(1.5, 1.5);
  m.locked.push_back(0);
  m.elements[middle] = {5, 6, 10, 16};
  m.elements.push_back({5, 16, 10, 9});
  const quadflow::ValenceCounts c = interior_valences(m);
  CHECK(c.interior == 5);  // 5, 6, 9, 10 and the new node
  CHECK(c.valence5 == 2);  // 5 and 10
  CHECK(c.other == 1);     // the new node, of valence 2
  CHECK(c.valence3 == 0);
  CHECK(c.irregular() == 3);
}

TEST_CASE("interior_valences: locked nodes and unused points are not counted", "[quad_valence]")
{
  quadflow::MixedMesh m = fixtures::quad_grid(2, 2);
  m.points.emplace_back(9., 9., 0.);  // used by no element
  m.locked.push_back(0);
  CHECK(interior_valences(m).interior == 1);
  m.locked.assign(m.points.size(), 1);
  CHECK(interior_valences(m).interior == 0);
  // locked may be empty: every used node is then interior (corners of valence 1, sides of 2)
  m.locked.clear();
  const quadflow::ValenceCounts c = interior_valences(m);
  CHECK(c.interior == 9);
  CHECK(c.other == 8);
}
