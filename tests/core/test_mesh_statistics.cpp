// Tests of include/quadflow/mesh_statistics.h
#include <catch2/catch.hpp>

#include "quadflow/mesh_statistics.h"

using quadflow::SurfaceMeshReport;

static SurfaceMeshReport report(int tag, const char *method, int quads, int triangles,
                                double min_sicn, double sum_sicn, int attempts = 1) {
  SurfaceMeshReport r;
  r.tag = tag;
  r.method = method;
  r.quads = quads;
  r.triangles = triangles;
  r.min_sicn = min_sicn;
  r.sum_sicn = sum_sicn;
  r.attempts = attempts;
  r.seconds = 0.5;
  return r;
}

TEST_CASE("summarize_meshes: totals over surfaces", "[mesh_statistics]") {
  const auto s = quadflow::summarize_meshes({
      report(1, "PoP + Blossom", 90, 10, 0.4, 80.),
      report(2, "PoP + Blossom", 50, 0, 0.7, 45.),
      report(3, "Frontal + Blossom", 40, 10, 0.2, 30., 2),
  });
  CHECK(s.surfaces == 3);
  CHECK(s.by_method.at("PoP + Blossom") == 2);
  CHECK(s.by_method.at("Frontal + Blossom") == 1);
  CHECK(s.quads == 180);
  CHECK(s.triangles == 20);
  CHECK(s.fallbacks == 1);
  CHECK(s.min_sicn == Approx(0.2));
  CHECK(s.mean_sicn == Approx(155. / 200.));
  CHECK(s.quad_fraction() == Approx(0.9));
  CHECK(s.seconds == Approx(1.5));
  CHECK(quadflow::describe_counts(s) ==
        "3 surfaces (1 Frontal + Blossom, 2 PoP + Blossom), 180 quads, 20 triangles");
}

TEST_CASE("summarize_meshes: irregular vertices before and after the finish add up",
          "[mesh_statistics]") {
  quadflow::SurfaceMeshReport a = report(1, "PoP + Blossom", 90, 0, 0.4, 80.);
  quadflow::SurfaceMeshReport b = report(2, "Frontal + Blossom", 40, 0, 0.2, 30.);
  a.irregular_made = 12;
  a.irregular_finished = 15;
  b.irregular_made = 7;
  b.irregular_finished = 5;
  const auto s = quadflow::summarize_meshes({a, b});
  CHECK(s.irregular_made == 19);
  CHECK(s.irregular_finished == 20);
}

TEST_CASE("summarize_meshes: a surface without elements does not set the minimum",
          "[mesh_statistics]") {
  const auto s = quadflow::summarize_meshes({
      report(1, "PoP + Blossom", 4, 0, 0.9, 3.6),
      report(2, "not meshed", 0, 0, 1., 0.),
  });
  CHECK(s.min_sicn == Approx(0.9));
  CHECK(s.mean_sicn == Approx(0.9));
  CHECK(s.by_method.at("not meshed") == 1);
}

TEST_CASE("summarize_meshes: empty input", "[mesh_statistics]") {
  const auto s = quadflow::summarize_meshes({});
  CHECK(s.surfaces == 0);
  CHECK(s.quads == 0);
  CHECK(s.mean_sicn == 0.);
  CHECK(s.quad_fraction() == 0.);
  CHECK(quadflow::describe_counts(s) == "0 surfaces, 0 quads, 0 triangles");
}

static std::string settings_reason(const SurfaceMeshReport &r) {
  if (r.method == "extruded") return "extruded";
  if (r.method == "discrete") return "discrete, no parametrization";
  return "";
}

TEST_CASE("describe_kept_triangles: grouped by reason, tags ascending", "[mesh_statistics]") {
  const std::vector<SurfaceMeshReport> reports = {
      report(66, "extruded", 10, 4, 0.5, 7.), report(1, "discrete", 0, 648, 0.9, 500.),
      report(62, "extruded", 10, 2, 0.5, 6.), report(5, "PoP + Blossom", 9, 3, 0.4, 6.)};
  const quadflow::KeptTriangles kept = quadflow::describe_kept_triangles(reports, settings_reason);
  CHECK(kept.surfaces == 3);
  CHECK(kept.text == "1 (discrete, no parametrization); 62, 66 (extruded)");
}

TEST_CASE("describe_kept_triangles: an all-quad surface of such a method is not named",
          "[mesh_statistics]") {
  const std::vector<SurfaceMeshReport> reports = {report(3, "extruded", 12, 0, 0.7, 9.),
                                                  report(4, "pattern quad4", 12, 0, 0.9, 11.)};
  const quadflow::KeptTriangles kept = quadflow::describe_kept_triangles(reports, settings_reason);
  CHECK(kept.surfaces == 0);
  CHECK(kept.text.empty());
}

TEST_CASE("describe_tag_ranges: ascending ranges of consecutive tags", "[mesh_statistics]")
{
  CHECK(quadflow::describe_tag_ranges({}) == "");
  CHECK(quadflow::describe_tag_ranges({7}) == "7");
  CHECK(quadflow::describe_tag_ranges({9, 1, 2, 3, 6, 10, 2}) == "1-3, 6, 9-10");
  CHECK(quadflow::describe_tag_ranges({4, 6, 8}) == "4, 6, 8");
}
