// Tests of include/quadflow/method_choice.h: the choice between a surface's candidate meshes,
// rule by rule.
#include <catch2/catch.hpp>

#include "quadflow/method_choice.h"

using quadflow::CandidateQuality;
using quadflow::ChainCandidate;
using quadflow::ChoiceRule;
using quadflow::ChoiceRules;
using quadflow::Verdict;

namespace {

  CandidateQuality quality(int quads, int triangles, double min_sicn)
  {
    CandidateQuality q;
    q.quads = quads;
    q.triangles = triangles;
    q.min_sicn = min_sicn;
    q.sum_sicn = (quads + triangles) * 0.9;
    return q;
  }

  ChainCandidate made(const CandidateQuality &q, bool last = false)
  {
    ChainCandidate c;
    c.quality = q;
    c.meshed = true;
    c.last = last;
    return c;
  }

  ChainCandidate failed(const char *why, const CandidateQuality &q, bool last = false)
  {
    ChainCandidate c = made(q, last);
    c.failure = why;
    c.meshed = false;
    return c;
  }

  const std::optional<CandidateQuality> none;

}  // namespace

TEST_CASE("better: valid first, then fewer triangles, then a higher minimum",
          "[method_choice]")
{
  CHECK(better(quality(10, 4, 0.1), quality(10, 0, -0.2)));
  CHECK_FALSE(better(quality(10, 0, -0.2), quality(10, 4, 0.1)));
  CHECK(better(quality(10, 0, 0.1), quality(10, 2, 0.9)));
  CHECK(better(quality(10, 0, 0.6), quality(12, 0, 0.5)));
  CHECK_FALSE(better(quality(10, 0, 0.5), quality(10, 0, 0.5)));
}

TEST_CASE("choose_pattern: kept from the pattern quality up, held below, dropped invalid",
          "[method_choice]")
{
  const ChoiceRules rules;
  CHECK(choose_pattern(quality(40, 0, 0.5), rules).verdict == Verdict::keep);
  const auto weak = choose_pattern(quality(40, 0, 0.49), rules);
  CHECK(weak.verdict == Verdict::hold);
  CHECK(weak.rule == ChoiceRule::pattern_weak);
  CHECK(choose_pattern(quality(40, 2, 0.9), rules).verdict == Verdict::hold);
  const auto invalid = choose_pattern(quality(40, 0, 1e-7), rules);
  CHECK(invalid.verdict == Verdict::try_next);
  CHECK(invalid.reason == "left an element of SICN 1e-07 (at most 1e-06)");
  ChoiceRules lenient;
  lenient.pattern_quality = 0.2;
  CHECK(choose_pattern(quality(40, 0, 0.3), lenient).verdict == Verdict::keep);
  // a layout that competes (hex6, or corners taken as flat) is held however good
  const auto untried = choose_pattern(quality(40, 0, 0.95), rules, true);
  CHECK(untried.verdict == Verdict::hold);
  CHECK(untried.rule == ChoiceRule::pattern_untried);
  CHECK(choose_pattern(quality(40, 0, 1e-7), rules, true).verdict == Verdict::try_next);
}

TEST_CASE("choose_method: a valid all-quad mesh is kept", "[method_choice]")
{
  const auto c = choose_method(made(quality(100, 0, 0.3)), none, ChoiceRules());
  CHECK(c.verdict == Verdict::keep);
  CHECK(c.rule == ChoiceRule::good);
  CHECK(c.reason.empty());
  CHECK_FALSE(c.out_of_time);
}

TEST_CASE("choose_method: triangles are held while a later method may do without",
          "[method_choice]")
{
  ChoiceRules rules;
  const auto mixed = quality(100, 3, 0.6);
  const auto first = choose_method(made(mixed), none, rules);
  CHECK(first.verdict == Verdict::hold);
  CHECK(first.rule == ChoiceRule::triangles);
  // a held mesh with fewer triangles stays held
  CHECK(choose_method(made(mixed), quality(90, 1, 0.2), rules).verdict == Verdict::try_next);
  // the last method: the better of the two is kept
  CHECK(choose_method(made(mixed, true), none, rules).verdict == Verdict::keep);
  CHECK(choose_method(made(mixed, true), quality(90, 1, 0.2), rules).verdict ==
        Verdict::keep_held);
  SECTION("one triangle on an odd boundary is no reason to go on")
  {
    rules.triangle_floor = 1;
    CHECK(choose_method(made(quality(100, 1, 0.6)), none, rules).verdict == Verdict::keep);
  }
  SECTION("nor any triangle when all-quad is not asked for")
  {
    rules.all_quad = false;
    CHECK(choose_method(made(mixed), none, rules).verdict == Verdict::keep);
  }
}

TEST_CASE("choose_method: all-quad by chords only is held below the chord quality",
          "[method_choice]")
{
  ChainCandidate c = made(quality(100, 0, 0.45));
  c.needed_chords = true;
  const auto weak = choose_method(c, none, ChoiceRules());
  CHECK(weak.verdict == Verdict::hold);
  CHECK(weak.rule == ChoiceRule::chords);
  c.quality.min_sicn = 0.5;
  CHECK(choose_method(c, none, ChoiceRules()).verdict == Verdict::keep);
  c.quality.min_sicn = 0.45;
  c.last = true;
  CHECK(choose_method(c, none, ChoiceRules()).verdict == Verdict::keep);
}

TEST_CASE("choose_method: a better held mesh wins over a good one", "[method_choice]")
{
  // a pattern mesh held below the pattern quality, against a worse all-quad PoP mesh
  const auto c = choose_method(made(quality(120, 0, 0.3)), quality(80, 0, 0.45), ChoiceRules());
  CHECK(c.verdict == Verdict::keep_held);
  CHECK(c.rule == ChoiceRule::held_better);
  CHECK(choose_method(made(quality(120, 0, 0.5)), quality(80, 0, 0.45), ChoiceRules()).verdict ==
        Verdict::keep);
}

TEST_CASE("choose_method: a failed method is dropped, or held as a last resort",
          "[method_choice]")
{
  const auto gone = choose_method(failed("failed", quality(0, 0, 1.)), none, ChoiceRules());
  CHECK(gone.verdict == Verdict::try_next);
  CHECK(gone.rule == ChoiceRule::failed);
  CHECK(gone.reason == "failed");
  // meshed, with elements, but one of them inverted: held, should nothing else mesh it
  const auto inverted = choose_method(made(quality(50, 0, -0.1)), none, ChoiceRules());
  CHECK(inverted.verdict == Verdict::hold);
  CHECK(inverted.reason == "left an element of SICN -0.1 (at most 1e-06)");
  CHECK(choose_method(made(quality(50, 0, -0.1)), quality(40, 6, 0.3), ChoiceRules()).verdict ==
        Verdict::try_next);
  // an error reported while meshing: not held unless Gmsh says the surface is meshed
  CHECK(choose_method(failed("reported an error", quality(50, 0, 0.7)), none, ChoiceRules())
          .verdict == Verdict::try_next);
}

TEST_CASE("choose_method: the last method is kept whatever happens, unless a mesh is held",
          "[method_choice]")
{
  const auto alone = choose_method(failed("produced no element", quality(0, 0, 1.), true), none,
                                   ChoiceRules());
  CHECK(alone.verdict == Verdict::keep);
  CHECK(alone.rule == ChoiceRule::last_method);
  CHECK(alone.reason == "produced no element");
  const auto held = choose_method(failed("failed", quality(0, 0, 1.), true),
                                  quality(30, 2, 0.4), ChoiceRules());
  CHECK(held.verdict == Verdict::keep_held);
  // even a held mesh that is not valid beats a failure at the end
  CHECK(choose_method(failed("failed", quality(0, 0, 1.), true), quality(30, 0, -0.3),
                      ChoiceRules())
          .verdict == Verdict::keep_held);
}

TEST_CASE("choose_method: a spent time budget ends the chain where there is a mesh to keep",
          "[method_choice]")
{
  ChainCandidate c = made(quality(100, 4, 0.6));
  c.past_deadline = true;
  const auto mixed = choose_method(c, none, ChoiceRules());
  CHECK(mixed.out_of_time);
  CHECK(mixed.verdict == Verdict::keep);
  CHECK(choose_method(c, quality(100, 0, 0.2), ChoiceRules()).verdict == Verdict::keep_held);
  // nothing to keep yet: the chain goes on, so that the surface is not left empty
  ChainCandidate f = failed("failed", quality(0, 0, 1.));
  f.past_deadline = true;
  const auto empty = choose_method(f, none, ChoiceRules());
  CHECK_FALSE(empty.out_of_time);
  CHECK(empty.verdict == Verdict::try_next);
  // the last method never reports the budget: it ends the chain anyway
  c.last = true;
  CHECK_FALSE(choose_method(c, none, ChoiceRules()).out_of_time);
}

TEST_CASE("keep_finish: fewer triangles or no worse, and never a valid mesh made invalid",
          "[method_choice]")
{
  const double min_quality = quadflow::kDegenerateSICN;
  CHECK(keep_finish(quality(90, 20, 0.4), quality(100, 0, 0.2), min_quality));
  CHECK(keep_finish(quality(100, 0, 0.4), quality(100, 0, 0.45), min_quality));
  CHECK_FALSE(keep_finish(quality(100, 0, 0.4), quality(100, 0, 0.35), min_quality));
  CHECK_FALSE(keep_finish(quality(90, 20, 0.4), quality(100, 0, -0.1), min_quality));
  // an invalid input: any valid result, or one no worse with no more triangles
  CHECK(keep_finish(quality(90, 20, -0.5), quality(90, 30, 0.1), min_quality));
  CHECK(keep_finish(quality(90, 20, -0.5), quality(90, 10, -0.4), min_quality));
  CHECK_FALSE(keep_finish(quality(90, 20, -0.5), quality(90, 30, -0.4), min_quality));
}

TEST_CASE("keep_polish and keep_smoothing: the same elements, no lower minimum",
          "[method_choice]")
{
  CHECK(keep_polish(quality(100, 0, 0.3), quality(100, 0, 0.3)));
  CHECK_FALSE(keep_polish(quality(100, 0, 0.3), quality(100, 0, 0.29)));
  CHECK_FALSE(keep_polish(quality(100, 0, 0.3), quality(99, 0, 0.5)));
  CHECK(keep_smoothing(quality(100, 2, 0.3), quality(100, 2, 0.4)));
  CHECK_FALSE(keep_smoothing(quality(100, 2, 0.3), quality(100, 1, 0.4)));
  CHECK_FALSE(keep_smoothing(quality(100, 2, -0.3), quality(100, 2, -0.2)));
}

TEST_CASE("topology_floor: the model's minimum falls by 0.02 at most, a fair surface stays fair",
          "[method_choice]")
{
  using quadflow::topology_floor;
  // a model whose minimum is high: no surface below it, less 0.02
  CHECK(topology_floor(0.9, 0.685) == Approx(0.665));
  // a model whose minimum is low: a surface may go down to the fair SICN, less 0.02
  CHECK(topology_floor(0.646, 0.152) == Approx(0.38));
  // a surface below the fair SICN already: 0.02 below its own minimum
  CHECK(topology_floor(0.3, 0.152) == Approx(0.28));
  CHECK(topology_floor(0.152, 0.152) == Approx(0.132));
}

TEST_CASE("keep_topology: fewer irregular vertices, valid, above the floor", "[method_choice]")
{
  using quadflow::keep_topology;
  using quadflow::StructuredQuality;
  const double valid = quadflow::kDegenerateSICN;
  const StructuredQuality before{quality(100, 0, 0.5), 20};
  // fewer irregular vertices above the floor
  CHECK(keep_topology(before, {quality(96, 0, 0.5), 8}, 0.48, valid));
  CHECK(keep_topology(before, {quality(96, 0, 0.48), 8}, 0.48, valid));
  CHECK_FALSE(keep_topology(before, {quality(96, 0, 0.47), 8}, 0.48, valid));
  // not fewer: nothing gained, whatever the quality
  CHECK_FALSE(keep_topology(before, {quality(96, 0, 0.6), 20}, 0.48, valid));
  // never triangles where there were none, never at or below Mesh.QuadflowMinQuality
  CHECK_FALSE(keep_topology(before, {quality(95, 2, 0.5), 8}, 0.48, valid));
  CHECK_FALSE(keep_topology(before, {quality(96, 0, 0.001), 8}, -1., 0.002));
  CHECK_FALSE(keep_topology(before, {quality(96, 0, -0.005), 8}, -1., valid));
  // an empty result is not a mesh
  CHECK_FALSE(keep_topology(before, {quality(0, 0, 1.), 0}, 0.48, valid));
}

namespace {

// The model's mean SICN once the changes flagged in made are made
double mean_after(const std::vector<quadflow::TopologyChange> &changes,
                  const std::vector<char> &made, double sum, int elements)
{
  for(std::size_t i = 0; i < changes.size(); i++)
    if(made[i]) {
      sum += changes[i].sum_sicn_change;
      elements += changes[i].element_change;
    }
  return sum / elements;
}

}  // namespace

TEST_CASE("select_topology_changes: the model's mean SICN does not fall", "[method_choice]")
{
  using quadflow::select_topology_changes;
  using quadflow::TopologyChange;
  // a model of 1000 elements of mean 0.9
  const double sum = 900.;
  const int elements = 1000;
  // margins (sum change - 0.9 x element change): 14, 0, -12, -3, -10; irregular vertices
  // removed per unit of margin: -, -, 1/6, 10, 2
  const std::vector<TopologyChange> changes{
    {10, 5., -10}, {4, -0.9, -1}, {2, -12., 0}, {30, -3., 0}, {20, -10., 0}};
  const std::vector<char> made = select_topology_changes(changes, sum, elements);
  // those that keep the mean first (margin 14), then 30 for 3, then 20 for 10; 2 for 12 would
  // take the mean below 0.9 (taken first, in index order, it would have left room for nothing)
  CHECK(made == std::vector<char>{1, 1, 0, 1, 1});
  CHECK(mean_after(changes, made, sum, elements) >= sum / elements);
  // nothing to make in a model without elements
  CHECK(select_topology_changes(changes, 0., 0) == std::vector<char>(5, 0));
}

TEST_CASE("select_topology_changes: a mean loss allowed is spent, not exceeded", "[method_choice]")
{
  using quadflow::select_topology_changes;
  using quadflow::TopologyChange;
  // a model of 1000 elements of mean 0.9, whose mean may fall to 0.89: a slack of 10
  const double sum = 900.;
  const int elements = 1000;
  const double loss = 0.01;
  // margins against 0.89 (sum change - 0.89 x element change): -6, -5, -3, 0.1; irregular
  // vertices removed per unit: 5, 4, 1, -
  const std::vector<TopologyChange> changes{{30, -6., 0}, {20, -5., 0}, {3, -3., 0}, {1, 9., 10}};
  const std::vector<char> made = select_topology_changes(changes, sum, elements, loss);
  // 0.1 + 10 of slack: 30 for 6, then 3 for 3 (20 for 5 would spend more than is left)
  CHECK(made == std::vector<char>{1, 0, 1, 1});
  const double mean = mean_after(changes, made, sum, elements);
  CHECK(mean >= sum / elements - loss);
  CHECK(mean < sum / elements);
  // without a loss allowed, only the change that raises the mean
  CHECK(select_topology_changes(changes, sum, elements) == std::vector<char>{0, 0, 0, 1});
  // a negative loss is none
  CHECK(select_topology_changes(changes, sum, elements, -1.) == std::vector<char>{0, 0, 0, 1});
}

namespace {

  CandidateQuality with_mean(CandidateQuality q, double mean_sicn)
  {
    q.sum_sicn = q.elements() * mean_sicn;
    return q;
  }

}  // namespace

TEST_CASE("split_remesh_reason: damaged when invalid or 0.02 below its coarse minimum, poor "
          "below 0.4", "[method_choice]")
{
  using quadflow::split_remesh_reason;
  using quadflow::SplitRemesh;
  const CandidateQuality coarse = quality(100, 0, 0.5);
  CHECK(split_remesh_reason(coarse, quality(400, 0, 0.6)) == SplitRemesh::none);
  // within the loss allowed
  CHECK(split_remesh_reason(coarse, quality(400, 0, 0.485)) == SplitRemesh::none);
  CHECK(split_remesh_reason(coarse, quality(400, 0, 0.47)) == SplitRemesh::damaged);
  CHECK(split_remesh_reason(coarse, quality(400, 0, -0.2)) == SplitRemesh::damaged);
  // as poor as a coarse mesh that was invalid already: invalid all the same
  CHECK(split_remesh_reason(quality(100, 0, -0.5), quality(400, 0, -0.5)) ==
        SplitRemesh::damaged);
  // no worse than the coarse mesh, but below the fair SICN
  CHECK(split_remesh_reason(quality(100, 0, 0.3), quality(400, 0, 0.31)) == SplitRemesh::poor);
  CHECK(split_remesh_reason(quality(100, 0, 0.4), quality(400, 0, 0.4)) == SplitRemesh::none);
  // a poor mean alone is not a reason (a fine mesh of the same curves is as poor)
  CHECK(split_remesh_reason(with_mean(coarse, 0.3), with_mean(quality(400, 0, 0.5), 0.3)) ==
        SplitRemesh::none);
}

TEST_CASE("keep_lighter_repair: fewer irregular vertices, valid, the model's minimum kept",
          "[method_choice]")
{
  using quadflow::keep_lighter_repair;
  using quadflow::StructuredQuality;
  const StructuredQuality repaired{quality(420, 0, 0.6), 12};
  // a corner of 165 degrees kept: 0.26 where the repair made 0.6; above the lowest minimum
  // of the surfaces that stay (0.2), the model's minimum does not move
  CHECK(keep_lighter_repair(repaired, {quality(400, 0, 0.26), 2}, 0.2));
  CHECK(keep_lighter_repair(repaired, {quality(400, 0, 0.26), 2}, 0.26));
  // below it, and more than 0.02 below the repaired one's: it would lower the model's
  CHECK_FALSE(keep_lighter_repair(repaired, {quality(400, 0, 0.26), 2}, 0.3));
  // within 0.02 of the repaired one's, whatever the floor
  CHECK(keep_lighter_repair(repaired, {quality(400, 0, 0.59), 2}, 0.8));
  CHECK_FALSE(keep_lighter_repair(repaired, {quality(400, 0, 0.57), 2}, 0.8));
  // not fewer irregular vertices
  CHECK_FALSE(keep_lighter_repair(repaired, {quality(400, 0, 0.6), 12}, 0.1));
  // invalid, or with more triangles
  CHECK_FALSE(keep_lighter_repair(repaired, {quality(400, 0, -0.1), 2}, -1.));
  CHECK_FALSE(keep_lighter_repair(repaired, {quality(398, 1, 0.6), 2}, 0.1));
}

TEST_CASE("remesh_replaces_split: valid, no more triangles, better by more than 0.02",
          "[method_choice]")
{
  using quadflow::remesh_replaces_split;
  using quadflow::SplitRemesh;
  using quadflow::StructuredQuality;
  const auto damaged = SplitRemesh::damaged;
  const StructuredQuality split{with_mean(quality(400, 0, 0.3), 0.8), 10};
  const auto fine = [](int triangles, double min_sicn, double mean, int irregular = 10) {
    return StructuredQuality{with_mean(quality(300, triangles, min_sicn), mean), irregular};
  };
  // the minimum higher by more than the loss, the mean no lower than the loss allows
  CHECK(remesh_replaces_split(split, fine(0, 0.33, 0.79), damaged));
  CHECK_FALSE(remesh_replaces_split(split, fine(0, 0.33, 0.77), damaged));
  CHECK_FALSE(remesh_replaces_split(split, fine(0, 0.31, 0.8), damaged));
  // a minimum raised by 0.1 may cost the mean 0.05, not more
  CHECK(remesh_replaces_split(split, fine(0, 0.4, 0.751), damaged));
  CHECK_FALSE(remesh_replaces_split(split, fine(0, 0.4, 0.745), damaged));
  // the mean higher by more than the loss, the minimum no lower than the loss allows
  CHECK(remesh_replaces_split(split, fine(0, 0.29, 0.85), damaged));
  CHECK_FALSE(remesh_replaces_split(split, fine(0, 0.27, 0.85), damaged));
  // never with more triangles, never invalid, never empty, never without a reason
  CHECK_FALSE(remesh_replaces_split(split, fine(2, 0.6, 0.9), damaged));
  CHECK_FALSE(remesh_replaces_split(split, fine(0, -0.1, 0.9), damaged));
  CHECK_FALSE(remesh_replaces_split(split, StructuredQuality(), damaged));
  CHECK_FALSE(remesh_replaces_split(split, fine(0, 0.6, 0.9), SplitRemesh::none));
  // a damaged split trades structure for quality; a poor one does not
  CHECK(remesh_replaces_split(split, fine(0, 0.6, 0.9, 30), damaged));
  CHECK_FALSE(remesh_replaces_split(split, fine(0, 0.6, 0.9, 11), SplitRemesh::poor));
  CHECK(remesh_replaces_split(split, fine(0, 0.6, 0.9, 10), SplitRemesh::poor));
  // an invalid split: any valid mesh without more triangles
  const StructuredQuality invalid{with_mean(quality(400, 0, -0.9), 0.8), 10};
  CHECK(remesh_replaces_split(invalid, fine(0, 0.01, 0.5, 40), damaged));
  CHECK_FALSE(remesh_replaces_split(invalid, fine(1, 0.5, 0.9), damaged));
}

TEST_CASE("remesh_comparable: a poor split's fine mesh within 1.5 times its elements",
          "[method_choice]")
{
  using quadflow::remesh_comparable;
  using quadflow::SplitRemesh;
  CHECK(remesh_comparable(3596, 3600, SplitRemesh::poor));
  CHECK(remesh_comparable(3596, 5394, SplitRemesh::poor));
  CHECK_FALSE(remesh_comparable(3596, 5394.5, SplitRemesh::poor));
  CHECK_FALSE(remesh_comparable(3596, 14017, SplitRemesh::poor));
  // a damaged split's fine mesh goes on whatever its size: it may mend an invalid surface
  CHECK(remesh_comparable(3596, 14017, SplitRemesh::damaged));
}

TEST_CASE("select_poor_remeshes: the worst first, within a tenth of the model's quads",
          "[method_choice]")
{
  using quadflow::select_poor_remeshes;
  // minimum SICN, quads; a model of 1000 quads allows 100
  const std::vector<CandidateQuality> poor = {quality(40, 0, 0.30), quality(50, 0, 0.10),
                                              quality(30, 0, 0.20), quality(20, 0, 0.35)};
  // 0.10 (50), then 0.20 (30): 80; 0.30 (40) would make 120, and the search stops there
  // (0.35, 20 quads, would fit: the worst first, not the most that fit)
  CHECK(select_poor_remeshes(poor, 1000) == std::vector<char>{0, 1, 1, 0});
  CHECK(select_poor_remeshes(poor, 1300) == std::vector<char>{1, 1, 1, 0});
  CHECK(select_poor_remeshes(poor, 10000) == std::vector<char>{1, 1, 1, 1});
  // the worst one always, even alone above the share
  CHECK(select_poor_remeshes(poor, 100) == std::vector<char>{0, 1, 0, 0});
  CHECK(select_poor_remeshes({}, 100).empty());
  // equal minima: the first in order first
  CHECK(select_poor_remeshes({quality(60, 0, 0.2), quality(60, 0, 0.2)}, 1000) ==
        std::vector<char>{1, 0});
}
