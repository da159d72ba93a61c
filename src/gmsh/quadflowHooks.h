// quadflow - the switches the patch adds to Gmsh's own files (and the one
// function of quadflow's that Gmsh calls outside meshing), declared once for
// both sides: the patched Gmsh files that define them include this header
// too, so that a signature that changes on one side does not compile.
// SPDX-License-Identifier: GPL-2.0-or-later
//
// Each switch is set through a scope below, so that an exception thrown by a
// Gmsh mesher or a quadflow stage cannot leave it set (demoted errors would
// then print as warnings for the rest of the run, and gmsh could exit 0).

#ifndef QUADFLOW_HOOKS_H
#define QUADFLOW_HOOKS_H

// GmshMessage.cpp: while demoted (per thread, nested), Msg::Error reports a
// warning instead and counts it apart, so that a method quadflow falls back
// from does not leave an error (and gmsh's exit code 1) behind.
void MsgDemoteErrors(bool demote);
int MsgDemotedErrorCount();
// The same on every thread at once (nested), for a Gmsh stage with OpenMP loops
// of its own; the count is the process's.
void MsgDemoteErrorsOnEveryThread(bool demote);
int MsgDemotedErrorCountOnEveryThread();

// meshGFaceOptimize.cpp: Blossom's topological pass checks the surface it
// recombines only, not every element of the model (per thread).
void RecombineChecksSurfaceOnly(bool only);

// meshGFace.cpp: boundary recovery leaves a surface pending instead of
// splitting curve segments (which would un-mesh the curves' other surfaces).
void MeshGFaceKeepCurves(bool keep);

// meshGFace.cpp: boundary recovery splits a surface's curves at most cap times
// over all its attempts and passes (0: no cap, Gmsh's own behaviour); setting
// it forgets the counts.
void MeshGFaceCapCurveSplits(int cap);

// quadflowVersion.cpp: "<version> (commit <git describe>)" of this build, for
// CommandLine.cpp's build information (gmsh -info, General.BuildInfo).
const char *QuadflowBuildVersion();

// Errors demoted to warnings on this thread while the scope lives, when asked.
class QuadflowDemotedErrors {
public:
  explicit QuadflowDemotedErrors(bool demote) : _demote(demote)
  {
    if(_demote) MsgDemoteErrors(true);
  }
  ~QuadflowDemotedErrors()
  {
    if(_demote) MsgDemoteErrors(false);
  }
  QuadflowDemotedErrors(const QuadflowDemotedErrors &) = delete;
  QuadflowDemotedErrors &operator=(const QuadflowDemotedErrors &) = delete;

private:
  const bool _demote;
};

// Errors demoted to warnings on every thread while the scope lives; how many
// were demoted meanwhile.
class QuadflowDemotedErrorsOnEveryThread {
public:
  QuadflowDemotedErrorsOnEveryThread()
    : _before(MsgDemotedErrorCountOnEveryThread())
  {
    MsgDemoteErrorsOnEveryThread(true);
  }
  ~QuadflowDemotedErrorsOnEveryThread() { MsgDemoteErrorsOnEveryThread(false); }
  int demoted() const { return MsgDemotedErrorCountOnEveryThread() - _before; }
  QuadflowDemotedErrorsOnEveryThread(
    const QuadflowDemotedErrorsOnEveryThread &) = delete;
  QuadflowDemotedErrorsOnEveryThread &
  operator=(const QuadflowDemotedErrorsOnEveryThread &) = delete;

private:
  const int _before;
};

// Curve splits of boundary recovery capped while the scope lives: Gmsh's own
// ten per attempt, over all attempts and passes instead of each. Ten splits
// refine a curve segment 1024 times where it intersects.
class QuadflowCappedCurveSplits {
public:
  static const int kMaxSplits = 10;
  QuadflowCappedCurveSplits() { MeshGFaceCapCurveSplits(kMaxSplits); }
  ~QuadflowCappedCurveSplits() { MeshGFaceCapCurveSplits(0); }
  QuadflowCappedCurveSplits(const QuadflowCappedCurveSplits &) = delete;
  QuadflowCappedCurveSplits &
  operator=(const QuadflowCappedCurveSplits &) = delete;
};

// Blossom's check reads only the surface being recombined while the scope
// lives (on this thread).
class QuadflowSurfaceOnlyRecombineCheck {
public:
  QuadflowSurfaceOnlyRecombineCheck() { RecombineChecksSurfaceOnly(true); }
  ~QuadflowSurfaceOnlyRecombineCheck() { RecombineChecksSurfaceOnly(false); }
  QuadflowSurfaceOnlyRecombineCheck(const QuadflowSurfaceOnlyRecombineCheck &) =
    delete;
  QuadflowSurfaceOnlyRecombineCheck &
  operator=(const QuadflowSurfaceOnlyRecombineCheck &) = delete;
};

// Boundary recovery keeps the curves as they are from keep() until release()
// or the end of the scope (Mesh2D's first pass over the surfaces, see
// quadflowBetweenMesh2DPasses).
class QuadflowKeptCurves {
public:
  QuadflowKeptCurves() = default;
  ~QuadflowKeptCurves() { release(); }
  void keep() { MeshGFaceKeepCurves(_kept = true); }
  void release()
  {
    if(_kept) MeshGFaceKeepCurves(_kept = false);
  }
  QuadflowKeptCurves(const QuadflowKeptCurves &) = delete;
  QuadflowKeptCurves &operator=(const QuadflowKeptCurves &) = delete;

private:
  bool _kept = false;
};

#endif
