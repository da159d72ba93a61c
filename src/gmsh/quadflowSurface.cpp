// quadflow - the per-surface dispatcher (see quadflowSurface.h)
// SPDX-License-Identifier: GPL-2.0-or-later

#include "quadflowSurface.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "Field.h"
#include "GEdge.h"
#include "GFace.h"
#include "GModel.h"
#include "GmshDefines.h"
#include "GmshMessage.h"
#include "MLine.h"
#include "OS.h"
#include "Octree.h"
#include "meshGFace.h"
#include "meshQuadQuasiStructured.h"
#include "quadflowHooks.h"
#include "quadflowOptions.h"
#include "quadflowParity.h"
#include "quadflowPatterns.h"
#include "quadflowRun.h"
#include "quadflowSurfaceMesh.h"
#include "quadflow/quad_valence.h"

using quadflow::CandidateQuality;
using quadflow::Verdict;

namespace {

  std::recursive_mutex &gmshMeshers()
  {
    static std::recursive_mutex lock;
    return lock;
  }

  // parity repairs during one Mesh2D, at most (each may send surfaces to be
  // meshed again)
  const int kMaxParityRepairs = 3;
  // requests of Gmsh's periodic mesher to split every bounding curve of a
  // surface, granted at most (each doubles the curves' segments)
  const int kMaxRefineRequests = 2;
  // below this minimum SICN, the kept mesh's shortest curve is looked at
  const double kNearlyFlat = 0.01;
  // a curve shorter than this fraction of its boundary's median segment is a
  // defect of the CAD model
  const double kTinyCurve = 1e-3;

  // One way to mesh a surface, as a concrete Gmsh algorithm and recombination
  // flag.
  struct Method {
    const char *name;
    int algorithm;
    bool recombine;
  };

  // The fallback chain, best first, tried after a pattern
  // (quadflowPatterns.cpp) did not fit or was not good enough; quadflow's
  // finish (triangles paired into quads, Winslow smoothing) follows each
  // method. It starts with Gmsh's Packing of Parallelograms plus Blossom
  // recombination when the guiding field was built. The last method needs
  // nothing but a valid boundary and is kept whatever its quality. MeshAdapt is
  // not in the chain: with the guiding field as background size it ran without
  // end on a cone's apex face.
  const Method popBlossom = {"PoP + Blossom", ALGO_2D_PACK_PRLGRMS, true};
  const Method chainTail[] = {
    {"Frontal-Delaunay + Blossom", ALGO_2D_FRONTAL, true},
    {"Frontal-Delaunay triangles", ALGO_2D_FRONTAL, false},
  };

  // Meshes the surface with a concrete Gmsh method through Gmsh's own
  // per-surface mesher, behind the lock, with errors demoted when a method
  // follows. The guiding field (the model's background field while quadflow
  // runs) is PoP's: other methods mesh without it, with the sizes of the
  // boundary and the global options. With it, Frontal-Delaunay on the periodic
  // face of a cone refined without end (4.4 GB after 13 minutes, BDS edge
  // collapses), the size vanishing at the apex.
  void meshWith(GFace *gf, const Method &method, bool print, bool demote)
  {
    const QuadflowDemotedErrors demoted(demote);
    const QuadflowGmshLock lock;
    const QuadflowSurfaceOnlyRecombineCheck check;
    FieldManager *fields = gf->model()->getFields();
    const int background = fields->getBackgroundField();
    if(method.algorithm != ALGO_2D_PACK_PRLGRMS &&
       backgroundMeshAndGuidingFieldExists(gf->model()))
      fields->setBackgroundFieldId(0);
    quadflowMeshSurfaceWith(gf, method.algorithm, method.recombine, print);
    fields->setBackgroundFieldId(background);
  }

  // The warning that names a surface whose Mesh.QuadflowTimeBudget is spent;
  // what tells where
  void warnTimeBudget(GFace *gf, const std::string &what)
  {
    Msg::Warning(
      "Quadflow: surface %d: time budget (Mesh.QuadflowTimeBudget %g "
      "s) spent %s",
      gf->tag(), quadflowSettings().timeBudget, what.c_str());
  }

  // Why no method could shape a surface well, when its boundary tells: a curve
  // far shorter than the boundary's segments, a defect of the CAD model (no
  // element with that curve as a side has a good shape). Empty otherwise.
  std::string tinyCurveNote(GFace *gf)
  {
    std::vector<double> segments;
    GEdge *shortest = nullptr;
    double shortestLength = 0.;
    for(GEdge *ge : gf->edges()) {
      if(ge->degenerate(0) || ge->lines.empty()) continue;
      double length = 0.;
      for(MLine *l : ge->lines) {
        const double s = l->getVertex(0)->distance(l->getVertex(1));
        length += s;
        segments.push_back(s);
      }
      if(length > 0. && (!shortest || length < shortestLength)) {
        shortest = ge;
        shortestLength = length;
      }
    }
    if(!shortest || segments.size() < 3) return "";
    std::nth_element(segments.begin(), segments.begin() + segments.size() / 2,
                     segments.end());
    const double median = segments[segments.size() / 2];
    if(!(shortestLength < kTinyCurve * median)) return "";
    char text[256];
    snprintf(text, sizeof(text),
             "; its curve %d is %g long, %.2g times the median segment of its "
             "boundary (%g): a defect of the CAD model (an element with that "
             "curve as a side cannot have a good shape)",
             shortest->tag(), shortestLength, shortestLength / median, median);
    return text;
  }

  // Why a candidate keeps its triangles when the mesh of its triangle-free
  // finish (after) was not kept (quadflow::keep_finish)
  std::string finishUndone(const CandidateQuality &before,
                           const CandidateQuality &after, double minQuality)
  {
    if(after.triangles >= before.triangles)
      return "the triangle-free finish paired none of them";
    char text[200];
    const std::string left =
      after.triangles ? std::to_string(after.triangles) + " triangles and " :
                        std::string();
    if(after.min_sicn <= 0.)
      snprintf(text, sizeof(text),
               "the triangle-free finish left %san inverted element (SICN "
               "%.3g) the smoother could not untangle",
               left.c_str(), after.min_sicn);
    else
      snprintf(text, sizeof(text),
               "the triangle-free finish left %san element of SICN %.3g, not "
               "above Mesh.QuadflowMinQuality (%.3g)",
               left.c_str(), after.min_sicn, minQuality);
    return text;
  }

  // A candidate mesh with its quality and the method that made it.
  struct Candidate {
    QuadflowSurfaceMesh mesh;
    CandidateQuality quality;
    std::string method;
    std::string trianglesKept; // why its finish left triangles, if it did
    // interior irregular vertices as the method made it and after the finish
    // (-1: not counted yet)
    int irregularMade = -1, irregularFinished = -1;
  };

  // The meshing of one surface: candidates made one after the other, the best
  // one kept.
  class SurfaceDispatch {
  public:
    // boundary: the surface's boundary segments (quadflowBoundarySegments)
    SurfaceDispatch(GFace *gf, bool print, QuadflowRun &run, int boundary)
      : _gf(gf), _print(print), _run(run), _start(TimeOfDay()),
        _budget(quadflowSettings().timeBudget)
    {
      const QuadflowSettings &settings = quadflowSettings();
      _rules.min_quality =
        std::max(settings.minQuality, quadflow::kDegenerateSICN);
      _rules.pattern_quality = settings.patternQuality;
      _rules.all_quad = settings.allQuad;
      // an odd boundary leaves one triangle at least
      _rules.triangle_floor = boundary % 2;
      _report.tag = gf->tag();
      _report.attempts = 0;
    }

    void mesh(std::vector<Method> chain);

  private:
    // The surface's budget or the model's (QuadflowRun::budget) spent
    bool outOfTime() const { return _budget.spent() || _run.budget.spent(); }
    // What a stage may take (0: no limit), within both
    double secondsLeft() const
    {
      return quadflow::within(_budget.left(), _run.budget.left());
    }
    void budgetSpent(const std::string &what);
    void tryPattern();
    bool tryMethod(const std::vector<Method> &chain, std::size_t k);
    bool refineRequested(bool last, bool &refused);
    std::string failureOf(bool refused, bool reportedError,
                          const CandidateQuality &q) const;
    void finishCandidate(Candidate &c, bool &chords);
    void polishKept();
    void keep(Candidate &&c);
    void record();

    GFace *const _gf;
    const bool _print;
    QuadflowRun &_run;
    const double _start;
    const quadflow::TimeBudget _budget; // Mesh.QuadflowTimeBudget
    quadflow::ChoiceRules _rules;
    QuadflowNodePool _pool;
    std::optional<Candidate> _held; // the best candidate so far, if any
    std::optional<Candidate> _kept; // the one to commit
    quadflow::SurfaceMeshReport _report;
    quadflow::FinishTotals _finished;
    QuadflowPatternAttempt _pattern;
    std::string _patternName;
    bool _cutByModelBudget = false;
  };

  // The triangle-free finish and the smoother on a candidate (kept only when
  // keep_finish says so); chords: the finish joined triangles by chords
  void SurfaceDispatch::finishCandidate(Candidate &c, bool &chords)
  {
    chords = false;
    c.irregularMade = c.irregularFinished =
      quadflow::interior_valences(c.mesh.mesh).irregular();
    const QuadflowSettings &settings = quadflowSettings();
    quadflow::SurfaceFinishOptions options;
    options.pair_triangles = settings.allQuad && c.quality.triangles > 0;
    options.smooth = settings.smoothing;
    if(!options.pair_triangles && !options.smooth) return;
    options.time_budget = secondsLeft();
    QuadflowFinished f = quadflowFinish(_gf, c.mesh, options, _pool);
    if(f.report.out_of_time) {
      budgetSpent("in the triangle-free finish and smoothing");
      c.trianglesKept = "the time budget ran out in the triangle-free finish";
    }
    if(!f.report.error.empty()) {
      _finished.count_finish(f.report, false);
      Msg::Warning("Quadflow: surface %d: no triangle-free finish (%s)",
                   _gf->tag(), f.report.error.c_str());
      c.trianglesKept = "no triangle-free finish (" + f.report.error + ")";
      return;
    }
    const CandidateQuality after = quadflowMeasure(f.mesh);
    const bool kept =
      quadflow::keep_finish(c.quality, after, _rules.min_quality);
    _finished.count_finish(f.report, kept);
    Msg::Debug("Quadflow: surface %d: finish %s (SICN %g -> %g, %d -> %d "
               "triangles, %d chords, %d patches, %d undone)",
               _gf->tag(), kept ? "kept" : "undone", c.quality.min_sicn,
               after.min_sicn, c.quality.triangles, after.triangles,
               f.report.removal.chords, f.report.smoothing.patches,
               f.report.smoothing.patches_rejected);
    if(!kept) {
      quadflowListRemovedLast(f, c.mesh);
      c.trianglesKept = finishUndone(c.quality, after, _rules.min_quality);
      return;
    }
    c.mesh = std::move(f.mesh);
    c.quality = after;
    c.irregularFinished = quadflow::interior_valences(c.mesh.mesh).irregular();
    chords = f.report.removal.chords > 0;
    if(after.triangles > 0 && c.trianglesKept.empty())
      c.trianglesKept = "the triangle-free finish paired all but " +
                        std::to_string(after.triangles) +
                        " (no walk or chord reaches another triangle)";
  }

  void SurfaceDispatch::tryPattern()
  {
    _pattern = quadflowMeshWithPattern(_gf, secondsLeft());
    if(!_pattern.meshed) {
      std::string sides;
      for(int n : _pattern.sides) sides += " " + std::to_string(n);
      Msg::Debug("Quadflow: surface %d: no pattern (%s; %d corners, sides%s)",
                 _gf->tag(), _pattern.reason.c_str(), _pattern.corners,
                 sides.c_str());
      return;
    }
    _report.attempts++;
    _patternName = kPatternMethodPrefix + _pattern.pattern;
    Candidate c{
      quadflowPatternCandidate(_gf, *_pattern.quads, _pool), {}, _patternName};
    c.quality = quadflowMeasure(c.mesh);
    bool chords = false;
    finishCandidate(c, chords);
    const quadflow::Choice choice =
      quadflow::choose_pattern(c.quality, _rules, _pattern.untried);
    if(choice.verdict == Verdict::keep) {
      keep(std::move(c));
      return;
    }
    if(choice.verdict == Verdict::hold) {
      Msg::Debug("Quadflow: surface %d: %s has min SICN %g, trying the chain "
                 "too",
                 _gf->tag(), _patternName.c_str(), c.quality.min_sicn);
      _held = std::move(c);
    }
    else
      Msg::Debug("Quadflow: surface %d: %s %s", _gf->tag(),
                 _patternName.c_str(), choice.reason.c_str());
  }

  // Gmsh's periodic mesher asks for every bounding curve to be split and the
  // surface meshed again when it fails: Mesh2D then doubles those curves up
  // to Mesh.MaxRetries times (a cone's apex face failed each time, 96 ->
  // 98304 segments). A failure of this method (refused). The last method may
  // have its request granted twice per surface (the surface is then meshed
  // again with its curves split; returns true), so that a surface every method
  // fails on still ends meshed: a cone's lateral face was left empty without.
  bool SurfaceDispatch::refineRequested(bool last, bool &refused)
  {
    refused = false;
    if(_gf->meshStatistics.status != GFace::PENDING ||
       !_gf->meshStatistics.refineAllEdges)
      return false;
    int granted = 0;
    {
      std::lock_guard<std::mutex> guard(_run.lock);
      granted = _run.refineRequests[_gf->tag()];
      if(last && granted < kMaxRefineRequests)
        _run.refineRequests[_gf->tag()]++;
    }
    if(last && granted < kMaxRefineRequests) {
      Msg::Warning(
        "Quadflow: surface %d: every method failed, its bounding curves are "
        "split and it is meshed again (%d of %d)",
        _gf->tag(), granted + 1, kMaxRefineRequests);
      return true;
    }
    _gf->meshStatistics.refineAllEdges = false;
    _gf->meshStatistics.status = GFace::FAILED;
    refused = true;
    return false;
  }

  std::string SurfaceDispatch::failureOf(bool refused, bool reportedError,
                                         const CandidateQuality &q) const
  {
    if(refused) return "failed (asked for its bounding curves to be refined)";
    if(_gf->meshStatistics.status != GFace::DONE) return "failed";
    if(reportedError) return "reported an error";
    if(q.elements() == 0) return "produced no element";
    return "";
  }

  // One method of the chain; false when the chain goes on, true when it ends
  // (a mesh kept, or the surface left to be meshed again by Mesh2D)
  bool SurfaceDispatch::tryMethod(const std::vector<Method> &chain,
                                  std::size_t k)
  {
    const Method &method = chain[k];
    const bool last = k + 1 == chain.size();
    _report.attempts++;
    const int errors = MsgDemotedErrorCount();
    meshWith(_gf, method, _print, !last);
    const bool reportedError = MsgDemotedErrorCount() > errors;
    bool refused = false;
    if(refineRequested(last, refused)) return true;
    // boundary recovery changed a curve: Mesh2D meshes this surface again later
    if(_gf->meshStatistics.status == GFace::PENDING) return true;

    quadflow::ChainCandidate c;
    c.meshed = _gf->meshStatistics.status == GFace::DONE;
    Candidate candidate{quadflowTakeMesh(_gf, _pool), {}, method.name};
    candidate.quality = quadflowMeasure(candidate.mesh);
    c.failure = failureOf(refused, reportedError, candidate.quality);
    if(c.failure.empty()) {
      try {
        finishCandidate(candidate, c.needed_chords);
      } catch(const std::exception &e) {
        Msg::Warning("Quadflow: surface %d: the finish of %s failed (%s)",
                     _gf->tag(), method.name, e.what());
        c.failure = "could not be finished";
      }
    }
    c.quality = candidate.quality;
    c.last = last;
    c.past_deadline = outOfTime();
    const std::optional<CandidateQuality> held =
      _held ? std::optional<CandidateQuality>(_held->quality) : std::nullopt;
    const quadflow::Choice choice = quadflow::choose_method(c, held, _rules);
    if(choice.out_of_time)
      budgetSpent(std::string("after ") + method.name +
                  ": no further method tried");
    const char *next = last ? "" : chain[k + 1].name;
    switch(choice.verdict) {
    case Verdict::keep_held:
      if(_held->quality.min_sicn <= _rules.min_quality)
        Msg::Warning(
          "Quadflow: surface %d: every method failed, keeping the mesh of %s, "
          "which has an element of SICN %g",
          _gf->tag(), _held->method.c_str(), _held->quality.min_sicn);
      // a held mesh was complete: the surface is meshed, whatever the method
      // after it left
      _held->mesh.status = GFace::DONE;
      keep(std::move(*_held));
      return true;
    case Verdict::keep:
      if(!choice.reason.empty())
        Msg::Warning(
          "Quadflow: surface %d: every method failed, the last one (%s) %s",
          _gf->tag(), method.name, choice.reason.c_str());
      keep(std::move(candidate));
      return true;
    default: break;
    }
    if(choice.rule == quadflow::ChoiceRule::failed)
      Msg::Warning("Quadflow: surface %d: %s %s, falling back to %s",
                   _gf->tag(), method.name, choice.reason.c_str(), next);
    else
      Msg::Debug("Quadflow: surface %d: %s left %d triangles (min SICN %g%s), "
                 "trying %s",
                 _gf->tag(), method.name, candidate.quality.triangles,
                 candidate.quality.min_sicn, c.needed_chords ? ", chords" : "",
                 next);
    if(choice.verdict == Verdict::hold) _held = std::move(candidate);
    return false;
  }

  // A surface that ran out of time: named in a warning when its own budget
  // ran out, in the post-pass's one warning when the model's did
  void SurfaceDispatch::budgetSpent(const std::string &what)
  {
    _finished.out_of_time++;
    if(!_budget.spent())
      _cutByModelBudget = true;
    else
      warnTimeBudget(_gf, what);
  }

  void SurfaceDispatch::keep(Candidate &&c)
  {
    _kept = std::move(c);
    _report.method = _kept->method;
    _report.quads = _kept->quality.quads;
    _report.triangles = _kept->quality.triangles;
    _report.min_sicn = _kept->quality.min_sicn;
    _report.sum_sicn = _kept->quality.sum_sicn;
    // a candidate that was not finished (a failed method kept as the last)
    if(_kept->irregularMade < 0)
      _kept->irregularMade = _kept->irregularFinished =
        quadflow::interior_valences(_kept->mesh.mesh).irregular();
    _report.irregular_made = _kept->irregularMade;
    _report.irregular_finished = _kept->irregularFinished;
    // (an odd boundary is not said here: waitsForParityRepair warns, or the
    // post-pass names it among the user's settings)
    if(_kept->quality.triangles == 0 || !quadflowSettings().allQuad) return;
    _report.triangles_kept = _kept->trianglesKept.empty() ?
                               "no triangle-free finish ran" :
                               _kept->trianglesKept;
    _report.triangles_kept += "; kept the mesh of " + _kept->method + " (" +
                              std::to_string(_report.attempts) +
                              (_report.attempts > 1 ? " methods" : " method") +
                              " tried)";
  }

  // The polish (quadflow::polish_worst_elements) on the mesh a surface keeps,
  // once every choice between methods is made, so that it changes none of
  // them: a pattern mesh lifted just over Mesh.QuadflowPatternQuality would
  // skip a PoP mesh that is better. Kept only if Gmsh's measure agrees that it
  // is no worse. Not started once the time budget is spent.
  void SurfaceDispatch::polishKept()
  {
    Candidate &c = *_kept;
    if(!quadflowSettings().polish || c.quality.elements() == 0) return;
    if(outOfTime()) return;
    quadflow::SurfaceFinishOptions options;
    options.polish = true;
    options.time_budget = secondsLeft();
    QuadflowFinished f;
    try {
      f = quadflowFinish(_gf, c.mesh, options, _pool);
    } catch(const std::exception &e) {
      Msg::Warning("Quadflow: surface %d: polish failed (%s)", _gf->tag(),
                   e.what());
      return;
    }
    if(!f.report.error.empty()) return; // the finish has warned already
    const CandidateQuality after = quadflowMeasure(f.mesh);
    const bool kept = quadflow::keep_polish(c.quality, after);
    _finished.count_polish(f.report, kept);
    if(!kept) {
      Msg::Debug("Quadflow: surface %d: polish undone (SICN %g -> %g)",
                 _gf->tag(), c.quality.min_sicn, after.min_sicn);
      return;
    }
    c.mesh = std::move(f.mesh);
    c.quality = after;
    _report.min_sicn = after.min_sicn;
    _report.sum_sicn = after.sum_sicn;
  }

  void SurfaceDispatch::record()
  {
    std::lock_guard<std::mutex> guard(_run.lock);
#if defined(_OPENMP)
    _run.threads = std::max(_run.threads, omp_get_num_threads());
#endif
    _run.reports[_report.tag] = _report;
    _run.finished.add(_finished);
    if(_cutByModelBudget) _run.cutByModelBudget.insert(_report.tag);
    if(!_pattern.candidate) return;
    QuadflowPatternTotals &p = _run.patterns;
    p.candidates++;
    if(!_pattern.meshed) {
      p.misses[_pattern.reason]++;
      return;
    }
    p.meshes++;
    if(_report.method != _patternName) {
      p.misses["the pattern mesh was worse"]++;
      return;
    }
    p.kept++;
    p.flattened += _pattern.flattened > 0;
    p.minSICN = std::min(p.minSICN, _report.min_sicn);
    p.sumSICN += _report.sum_sicn;
    p.elements += _report.quads + _report.triangles;
    if(_report.min_sicn < quadflowSettings().patternQuality) p.belowTarget++;
  }

  void SurfaceDispatch::mesh(std::vector<Method> chain)
  {
    if(quadflowSettings().patterns && !_rules.triangle_floor) {
      try {
        tryPattern();
      } catch(const std::exception &e) {
        Msg::Warning("Quadflow: surface %d: pattern failed (%s)", _gf->tag(),
                     e.what());
        _gf->deleteMesh();
      }
    }
    for(std::size_t k = 0; !_kept && k < chain.size(); k++)
      if(tryMethod(chain, k)) break;
    if(!_kept) return; // left to Mesh2D, to be meshed again
    if(_report.quads + _report.triangles > 0) {
      polishKept();
      // a nearly flat element the boundary explains: the user is told where
      if(_report.min_sicn < kNearlyFlat) {
        const std::string note = tinyCurveNote(_gf);
        if(!note.empty())
          Msg::Warning("Quadflow: surface %d: min SICN %g%s", _gf->tag(),
                       _report.min_sicn, note.c_str());
      }
    }
    quadflowCommitMesh(_gf, _kept->mesh, _pool);
    _report.seconds = TimeOfDay() - _start;
    if(outOfTime() && !_finished.out_of_time) {
      char took[32];
      snprintf(took, sizeof(took), "(%.3g s)", _report.seconds);
      budgetSpent(took);
    }
    Msg::Debug("Quadflow: surface %d: kept %s, %d quads, %d triangles, min "
               "SICN %g (%.3g s)",
               _gf->tag(), _report.method.c_str(), _report.quads,
               _report.triangles, _report.min_sicn, _report.seconds);
    record();
  }

  // The surface waits for the parity repair between Mesh2D's passes when
  // boundary recovery split one of its curve segments since the global pass
  // (quadflowBetweenMesh2DPasses changes curves other surfaces read; so on any
  // number of threads)
  bool waitsForParityRepair(GFace *gf, QuadflowRun &run, int boundary)
  {
    if(boundary % 2 == 0) return false;
    if(run.parity.method != QUADFLOW_PARITY_NONE &&
       run.repairs < kMaxParityRepairs) {
      Msg::Debug("Quadflow: surface %d has an odd boundary (%d segments): it "
                 "waits for a parity repair",
                 gf->tag(), boundary);
      {
        std::lock_guard<std::mutex> guard(run.lock);
        run.oddBoundaries[gf->tag()] = boundary;
      }
      gf->meshStatistics.status = GFace::PENDING;
      return true;
    }
    // with the parity pass off, the post-pass's Info line names it (the user's
    // choice)
    if(run.parity.method != QUADFLOW_PARITY_NONE)
      Msg::Warning(
        "Quadflow: surface %d has an odd number of boundary segments (%d) "
        "after %d parity repairs: it cannot be meshed with quads only",
        gf->tag(), boundary, run.repairs);
    return false;
  }

} // namespace

void quadflowMeshSurfaceWith(GFace *gf, int algorithm, bool recombine,
                             bool print)
{
  const int ownAlgorithm = gf->meshAttributes.algorithm;
  const int ownRecombine = gf->meshAttributes.recombine;
  gf->meshAttributes.algorithm = algorithm;
  gf->meshAttributes.recombine = recombine ? 1 : 0;
  meshGFace mesher;
  mesher(gf, print);
  gf->meshAttributes.algorithm = ownAlgorithm;
  gf->meshAttributes.recombine = ownRecombine;
}

QuadflowGmshLock::QuadflowGmshLock() { gmshMeshers().lock(); }
QuadflowGmshLock::~QuadflowGmshLock() { gmshMeshers().unlock(); }

namespace {

  // One more surface being meshed while it lives; the run's most at once
  class MeshingNow {
  public:
    explicit MeshingNow(QuadflowRun &run) : _run(run)
    {
      const int now = ++_run.meshing;
      int most = _run.mostAtOnce.load();
      while(now > most && !_run.mostAtOnce.compare_exchange_weak(most, now)) {}
    }
    ~MeshingNow() { --_run.meshing; }
    MeshingNow(const MeshingNow &) = delete;
    MeshingNow &operator=(const MeshingNow &) = delete;

  private:
    QuadflowRun &_run;
  };

} // namespace

void quadflowMeshSurface(GFace *gf, bool print, QuadflowRun &run,
                         bool guidingField)
{
  const MeshingNow counted(run);
  // Packing of Parallelograms looks the guiding field up: from a clean start
  // on each surface, so that its mesh does not depend on what this thread
  // looked up before (the curves and surfaces it happened to mesh)
  Octree_ForgetPreviousElements();
  std::vector<Method> chain;
  if(guidingField)
    chain.push_back(popBlossom);
  else
    Msg::Debug("Quadflow: surface %d: no guiding field, skipping Packing of "
               "Parallelograms",
               gf->tag());
  chain.insert(chain.end(), std::begin(chainTail), std::end(chainTail));
  const int boundary = quadflowBoundarySegments(gf);
  if(waitsForParityRepair(gf, run, boundary)) return;
  SurfaceDispatch(gf, print, run, boundary).mesh(chain);
}
