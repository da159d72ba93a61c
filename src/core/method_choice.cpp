// src/core/method_choice.cpp: see include/quadflow/method_choice.h
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/method_choice.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace quadflow {

namespace {

  std::string invalid_reason(double min_sicn, double min_quality)
  {
    char text[128];
    std::snprintf(text, sizeof(text), "left an element of SICN %g (at most %g)", min_sicn,
                  min_quality);
    return text;
  }

  Choice verdict(Verdict v, ChoiceRule rule, Choice choice)
  {
    choice.verdict = v;
    choice.rule = rule;
    return choice;
  }

}  // namespace

bool better(const CandidateQuality &a, const CandidateQuality &b)
{
  if((a.min_sicn > 0.) != (b.min_sicn > 0.)) return a.min_sicn > 0.;
  if(a.triangles != b.triangles) return a.triangles < b.triangles;
  return a.min_sicn > b.min_sicn;
}

Choice choose_pattern(const CandidateQuality &pattern, const ChoiceRules &rules, bool compete)
{
  Choice choice;
  if(!(pattern.min_sicn > rules.min_quality)) {
    choice.reason = invalid_reason(pattern.min_sicn, rules.min_quality);
    return verdict(Verdict::try_next, ChoiceRule::failed, choice);
  }
  if(compete) return verdict(Verdict::hold, ChoiceRule::pattern_untried, choice);
  if(pattern.triangles == 0 && pattern.min_sicn >= rules.pattern_quality)
    return verdict(Verdict::keep, ChoiceRule::good, choice);
  return verdict(Verdict::hold, ChoiceRule::pattern_weak, choice);
}

Choice choose_method(const ChainCandidate &candidate,
                     const std::optional<CandidateQuality> &held, const ChoiceRules &rules)
{
  const CandidateQuality &q = candidate.quality;
  Choice choice;
  choice.reason = candidate.failure;
  if(choice.reason.empty() && q.min_sicn <= rules.min_quality)
    choice.reason = invalid_reason(q.min_sicn, rules.min_quality);
  const bool good = choice.reason.empty();
  // with the budget spent, the chain stops where there is something to keep
  choice.out_of_time = !candidate.last && candidate.past_deadline && (good || held);
  const bool final = candidate.last || choice.out_of_time;
  const Verdict hold_if_better = !held || better(q, *held) ? Verdict::hold : Verdict::try_next;

  if(good && !final && rules.all_quad && q.triangles > rules.triangle_floor)
    return verdict(hold_if_better, ChoiceRule::triangles, choice);
  if(good && !final && candidate.needed_chords && q.min_sicn < rules.chord_quality)
    return verdict(hold_if_better, ChoiceRule::chords, choice);
  // a mesh with triangles never beats an all-quad valid one, a held pattern mesh can
  if(held && (final || good) && (!good || better(*held, q)))
    return verdict(Verdict::keep_held, ChoiceRule::held_better, choice);
  if(good) return verdict(Verdict::keep, ChoiceRule::good, choice);
  if(final) return verdict(Verdict::keep, ChoiceRule::last_method, choice);
  // a complete but invalid mesh is still better than none, should every later method fail
  // to mesh the surface at all (a cone's apex face did): held as a last resort
  const bool last_resort = candidate.meshed && q.elements() > 0 && hold_if_better == Verdict::hold;
  return verdict(last_resort ? Verdict::hold : Verdict::try_next, ChoiceRule::failed, choice);
}

bool keep_finish(const CandidateQuality &before, const CandidateQuality &after,
                 double min_quality)
{
  // all-quad and valid beats mixed and valid, whatever the minimum; otherwise the smoother
  // must not have made the mesh worse. A mesh no better than degenerate is still replaced
  // by one with fewer triangles that is no worse.
  const bool valid = after.min_sicn > min_quality;
  const bool no_worse = after.min_sicn >= before.min_sicn;
  return (valid && (after.triangles < before.triangles || no_worse ||
                    before.min_sicn <= min_quality)) ||
         (after.triangles <= before.triangles && no_worse);
}

bool keep_polish(const CandidateQuality &before, const CandidateQuality &after)
{
  return after.min_sicn >= before.min_sicn && after.triangles == before.triangles &&
         after.quads == before.quads;
}

bool keep_smoothing(const CandidateQuality &before, const CandidateQuality &after)
{
  return after.min_sicn >= before.min_sicn && after.min_sicn > 0. &&
         after.triangles == before.triangles;
}

namespace {

  double mean_sicn(const CandidateQuality &q)
  {
    return q.elements() ? q.sum_sicn / q.elements() : 1.;
  }

}  // namespace

SplitRemesh split_remesh_reason(const CandidateQuality &coarse, const CandidateQuality &split)
{
  if(split.min_sicn <= 0. || split.min_sicn < coarse.min_sicn - kSplitSICNLoss)
    return SplitRemesh::damaged;
  return split.min_sicn < kTopologyFairSICN ? SplitRemesh::poor : SplitRemesh::none;
}

bool keep_lighter_repair(const StructuredQuality &repaired, const StructuredQuality &lighter,
                         double model_floor)
{
  const CandidateQuality &r = repaired.quality, &l = lighter.quality;
  if(lighter.irregular >= repaired.irregular || l.min_sicn <= 0. || l.triangles > r.triangles)
    return false;
  return l.min_sicn >= model_floor || l.min_sicn >= r.min_sicn - kSplitSICNLoss;
}

bool remesh_comparable(int split_elements, double fine_elements, SplitRemesh reason)
{
  if(reason != SplitRemesh::poor) return true;
  return fine_elements <= kPoorRemeshElementRatio * split_elements;
}

bool remesh_replaces_split(const StructuredQuality &split, const StructuredQuality &remesh,
                           SplitRemesh reason)
{
  const CandidateQuality &s = split.quality, &r = remesh.quality;
  if(reason == SplitRemesh::none || r.elements() == 0 || r.min_sicn <= 0. ||
     r.triangles > s.triangles)
    return false;
  if(s.min_sicn <= 0.) return true;
  if(reason == SplitRemesh::poor && remesh.irregular > split.irregular) return false;
  const double min_gain = r.min_sicn - s.min_sicn;
  const double mean_gain = mean_sicn(r) - mean_sicn(s);
  // a minimum raised much may cost the mean up to half of what it gains: the model's
  // minimum is its worst surface's (ring.brep: 0.0009 -> 0.134, mean 0.200 -> 0.144)
  const double mean_loss_allowed = std::max(kSplitSICNLoss, min_gain / 2);
  return (min_gain > kSplitSICNLoss && mean_gain >= -mean_loss_allowed) ||
         (mean_gain > kSplitSICNLoss && min_gain >= -kSplitSICNLoss);
}

std::vector<char> select_poor_remeshes(const std::vector<CandidateQuality> &poor,
                                       int model_quads)
{
  std::vector<std::size_t> order(poor.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return poor[a].min_sicn < poor[b].min_sicn;
  });
  const double allowed = kPoorRemeshQuadShare * model_quads;
  std::vector<char> taken(poor.size(), 0);
  int quads = 0;
  for(std::size_t i : order) {
    if(quads > 0 && quads + poor[i].quads > allowed) break;
    taken[i] = 1;
    quads += std::max(poor[i].quads, 1);
  }
  return taken;
}

double topology_floor(double surface_min, double model_min)
{
  return std::min(surface_min, std::max(model_min, kTopologyFairSICN)) - kTopologySICNLoss;
}

bool keep_topology(const StructuredQuality &before, const StructuredQuality &after,
                   double min_sicn_floor, double min_quality)
{
  const CandidateQuality &a = after.quality;
  return a.elements() > 0 && after.irregular < before.irregular &&
         a.triangles == before.quality.triangles && a.min_sicn > min_quality &&
         a.min_sicn >= min_sicn_floor;
}

namespace {

  // A change's effect on the model's sum of SICN minus mean x elements: the mean stays where
  // it was while the sum of these over the changes made is not negative
  double mean_margin(const TopologyChange &c, double mean)
  {
    return c.sum_sicn_change - mean * c.element_change;
  }

}  // namespace

std::vector<char> select_topology_changes(const std::vector<TopologyChange> &changes,
                                          double sum_sicn, int elements, double mean_loss)
{
  std::vector<char> made(changes.size(), 0);
  if(elements <= 0) return made;
  // the least mean allowed: the changes made keep sum + their sum changes at least least x
  // (elements + their element changes), i.e. the sum of their margins at least -loss x elements
  const double loss = std::max(0., mean_loss);
  const double least = sum_sicn / elements - loss;
  double margin = loss * elements;
  std::vector<std::size_t> lowering;
  for(std::size_t i = 0; i < changes.size(); i++) {
    const double m = mean_margin(changes[i], least);
    if(m >= 0.) {
      made[i] = 1;
      margin += m;
    }
    else
      lowering.push_back(i);
  }
  // most irregular vertices removed per unit of margin spent first; ties by index
  auto gain = [&](std::size_t i) {
    return changes[i].irregular_removed / -mean_margin(changes[i], least);
  };
  std::stable_sort(lowering.begin(), lowering.end(),
                   [&](std::size_t a, std::size_t b) { return gain(a) > gain(b); });
  for(std::size_t i : lowering) {
    const double m = mean_margin(changes[i], least);
    if(margin + m < 0.) continue;
    made[i] = 1;
    margin += m;
  }
  return made;
}

}  // namespace quadflow
