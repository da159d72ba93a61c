// quadflow - its Gmsh options (Mesh.Quadflow...), declared for Gmsh's option
// table
// SPDX-License-Identifier: GPL-2.0-or-later

#ifndef QUADFLOW_OPTIONS_H
#define QUADFLOW_OPTIONS_H

#include <string>

// Values of quadflow's options, read by the adapter. Written only through the
// accessors below, i.e. by Gmsh's option system (CLI, .geo, API, GUI), never
// while surfaces are being meshed.
struct QuadflowSettings {
  double minQuality = 0.;
  double parity = 1.; // a QuadflowParityMethod
  bool allQuad = true; // the triangle-free finish
  bool smoothing = true; // the Winslow smoother
  bool polish = true; // then the worst elements raised, node by node
  bool patterns = true; // quad patterns for disk-like surfaces
  double patternQuality = 0.5; // a pattern mesh this good is kept without PoP
  double timeBudget = 120.; // seconds per surface, 0: none
  double modelTimeBudget = 600.; // seconds for a model's surfaces, 0: none
  bool topology = true; // cavity remeshing of the all-quad surfaces
  double topologyMeanLoss = 0.01; // the model's mean SICN may fall that much
  bool subdivide = false; // mesh at twice the size, then split every quad
  bool unmeshedError = true; // a surface every method failed on: an error
};
const QuadflowSettings &quadflowSettings();

// Accessors in the form of Gmsh's opt_* functions (OPT_ARGS_NUM)
double opt_mesh_quadflow_min_quality(int num, int action, double val);
double opt_mesh_quadflow_parity(int num, int action, double val);
double opt_mesh_quadflow_all_quad(int num, int action, double val);
double opt_mesh_quadflow_smoothing(int num, int action, double val);
double opt_mesh_quadflow_polish(int num, int action, double val);
double opt_mesh_quadflow_patterns(int num, int action, double val);
double opt_mesh_quadflow_pattern_quality(int num, int action, double val);
double opt_mesh_quadflow_time_budget(int num, int action, double val);
double opt_mesh_quadflow_model_time_budget(int num, int action, double val);
double opt_mesh_quadflow_topology(int num, int action, double val);
double opt_mesh_quadflow_topology_mean_loss(int num, int action, double val);
double opt_mesh_quadflow_subdivide(int num, int action, double val);
double opt_mesh_quadflow_unmeshed_error(int num, int action, double val);

// Mesh.Algorithm as a string: a 2D algorithm's name, as -algo spells it
std::string opt_mesh_algo2d_name(int num, int action, const std::string &val);

// The value of a 2D algorithm's name (case-insensitive) or number, -1 if
// unknown
int quadflowAlgorithm2DFromName(const std::string &name);

#endif
