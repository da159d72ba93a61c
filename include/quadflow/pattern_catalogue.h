// include/quadflow/pattern_catalogue.h: the pattern files of patterns/, read and checked.
// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
#include <istream>
#include <string>
#include <vector>

#include "quadflow/pattern.h"

namespace quadflow {

/// The patterns a run may use, each completed (complete_pattern), mirror images included.
struct PatternCatalogue {
  std::vector<Pattern> patterns;
};

/// One pattern file read.
struct PatternReading {
  Pattern pattern;     ///< completed when error is empty
  bool mirror = false; ///< the file asks for its mirror image too ("mirror yes")
  std::string error;   ///< empty, or "origin:line: what is wrong"
};

/// Reads one pattern in the format of patterns/README.md and checks it (complete_pattern,
/// and the file's own chord count and w rows against the chords found in the layout).
/// @param[in] in      the file's text
/// @param[in] origin  the name errors give, e.g. "patterns/tri3.pat"
PatternReading read_pattern(std::istream &in, const std::string &origin);

/// Several pattern files read into one catalogue.
struct CatalogueReading {
  PatternCatalogue catalogue;       ///< the valid patterns (and their mirror images)
  std::vector<std::string> errors;  ///< one per file that is not (names must be unique)
};

/// Reads pattern files from disk.
CatalogueReading read_pattern_files(const std::vector<std::string> &paths);

/// quadflow's own catalogue: the files of patterns/, compiled in by the build.
CatalogueReading builtin_patterns();

}  // namespace quadflow
