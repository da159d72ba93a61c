// quadflow - the Winslow smoother and the polish on meshes already made, one
// surface at a time
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_SMOOTHING_H
#define QUADFLOW_SMOOTHING_H

#include <cstddef>
#include <memory>
#include <optional>

#include "quadflowSurfaceMesh.h"
#include "quadflow/method_choice.h"

class GFace;

// What the smoother did, summed over the surfaces it was given
struct QuadflowSmoothed {
  int smoothed = 0, kept = 0, patches = 0, polished = 0;
  int irregularBefore = 0, irregularAfter = 0; // interior ones
  int cornersRepaired = 0; // elements re-split for a frozen corner, kept
  int lighterKept = 0; // surfaces that kept the lighter repair
  int cornersLeft = 0; // the repairs those surfaces did without
  double minBefore = 1., minAfter = 1., sumBefore = 0., sumAfter = 0.;
  std::size_t elements = 0;
};

// One surface's smoothing, made and not committed: the mesh taken out of the
// surface, the smoothed one with every frozen corner repaired and, where that
// repaired some and a lighter sine was asked for, the one that repairs only
// the corners at or below it
struct QuadflowPendingSmoothing {
  GFace *gf = nullptr;
  std::unique_ptr<QuadflowNodePool> pool;
  QuadflowSurfaceMesh given;
  quadflow::CandidateQuality before;
  QuadflowFinished repaired;
  std::optional<QuadflowFinished> lighter;
  quadflow::StructuredQuality repairedQuality, lighterQuality; // with lighter
};

// The smoother (and the polish, when asked) on gf's mesh, which it takes out
// of gf; lighterSine 0: no lighter repair
QuadflowPendingSmoothing quadflowSmoothPending(GFace *gf, double lighterSine);

// The pending smoothing put into its surface: the lighter one when
// useLighter, else the repaired one, kept only when keep_smoothing says so
// (else the mesh it was given); the quality of the mesh it leaves
quadflow::CandidateQuality quadflowCommitSmoothing(QuadflowPendingSmoothing &p,
                                                   bool useLighter,
                                                   QuadflowSmoothed &total);

// The smoother (and the polish, when asked) on one surface's mesh, kept
// only when keep_smoothing says so; the quality of the mesh it leaves
quadflow::CandidateQuality quadflowSmoothSurface(GFace *gf,
                                                 QuadflowSmoothed &total);

#endif
