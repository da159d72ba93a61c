// quadflow - the subdivision's post-pass (Mesh.QuadflowSubdivide): the split
// model smoothed, the surfaces the split made worse or left poor meshed again
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_SPLIT_REPAIR_H
#define QUADFLOW_SPLIT_REPAIR_H

class GModel;
struct QuadflowRun;

// What the subdivision did to the interior irregular vertices (the smoother's
// repair of flat corners may add some), and whether it failed
struct QuadflowSplitOutcome {
  bool asked = false, failed = false;
  int irregular = 0;
};

// With Mesh.QuadflowSubdivide: every quad split into four, then each quadflow
// surface smoothed, as the split put the new nodes where the coarse quads'
// shapes say; the surfaces it made worse (split_remesh_reason), and the poor
// ones select_poor_remeshes takes, meshed again from their split curves, the
// new mesh kept where remesh_replaces_split says (run's reports then the new
// mesh's). A surface valid before the split, not after it and not mended
// fails the split (quadflowSplitFailed). Does nothing when the sizes were not
// doubled for this run.
QuadflowSplitOutcome quadflowSubdivideCoarseMesh(GModel *m, QuadflowRun &run);

#endif
