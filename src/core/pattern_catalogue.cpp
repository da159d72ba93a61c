// src/core/pattern_catalogue.cpp: the reader of pattern files (format: patterns/README.md).
// SPDX-License-Identifier: GPL-2.0-or-later
#include "quadflow/pattern_catalogue.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace quadflow {

namespace detail {
  // defined by the build: the text of every patterns/*.pat (cmake/EmbedPatterns.cmake)
  struct EmbeddedPatternFile {
    const char *name;
    const char *text;
  };
  extern const EmbeddedPatternFile embedded_pattern_files[];
  extern const int embedded_pattern_file_count;
}  // namespace detail

namespace {

  // A line split into words, comments (from '#') removed.
  std::vector<std::string> words(const std::string &line)
  {
    std::istringstream in(line.substr(0, line.find('#')));
    std::vector<std::string> w;
    for(std::string s; in >> s;) w.push_back(s);
    return w;
  }

  bool to_int(const std::string &s, int &v)
  {
    std::size_t used = 0;
    try {
      v = std::stoi(s, &used);
    } catch(...) {
      return false;
    }
    return used == s.size();
  }

  bool to_double(const std::string &s, double &v)
  {
    std::size_t used = 0;
    try {
      v = std::stod(s, &used);
    } catch(...) {
      return false;
    }
    return used == s.size();
  }

}  // namespace

PatternReading read_pattern(std::istream &in, const std::string &origin)
{
  PatternReading r;
  Pattern &p = r.pattern;
  int line_no = 0;
  auto error = [&](int line, const std::string &what) {
    r.error = origin + ":" + std::to_string(line) + ": " + what;
    return r;
  };
  std::vector<std::vector<std::string>> lines;  // by line number - 1
  for(std::string line; std::getline(in, line);) lines.push_back(words(line));

  std::map<std::string, int> seen;  // keyword -> line
  std::vector<int> quad_line, corner_ids;
  std::vector<std::vector<int>> w_rows;
  std::vector<int> w_lines;
  int chords = -1;
  // reads `count` lines of numbers after the keyword's line
  auto block = [&](std::size_t count, std::size_t width, std::vector<std::vector<double>> &rows) {
    for(std::size_t k = 0; k < count; k++) {
      std::vector<std::string> w;
      while(line_no < (int)lines.size() && (w = lines[line_no]).empty()) line_no++;
      if(line_no >= (int)lines.size())
        return error(line_no, "the file ends " + std::to_string(count - k) +
                                " lines too early")
          .error;
      line_no++;
      if(w.size() != width)
        return error(line_no, "expected " + std::to_string(width) + " numbers, found " +
                                std::to_string(w.size()))
          .error;
      rows.emplace_back();
      for(const auto &s : w) {
        double v;
        if(!to_double(s, v)) return error(line_no, "not a number: " + s).error;
        rows.back().push_back(v);
      }
    }
    return std::string();
  };

  while(line_no < (int)lines.size()) {
    const std::vector<std::string> w = lines[line_no++];
    if(w.empty()) continue;
    const std::string &key = w[0];
    const int here = line_no;
    static const std::set<std::string> repeatable = {"w"};
    if(!repeatable.count(key) && seen.count(key))
      return error(here, "'" + key + "' given twice (first on line " +
                           std::to_string(seen[key]) + ")");
    seen[key] = here;
    std::vector<int> ints;
    auto integers = [&](std::size_t from) {
      ints.clear();
      for(std::size_t k = from; k < w.size(); k++) {
        int v;
        if(!to_int(w[k], v)) return false;
        ints.push_back(v);
      }
      return true;
    };
    if(key == "pattern") {
      if(w.size() != 2) return error(here, "'pattern' takes one name");
      p.name = w[1];
    }
    else if(key == "source") {
      for(std::size_t k = 1; k < w.size(); k++) p.source += (k > 1 ? " " : "") + w[k];
    }
    else if(key == "points" || key == "quads") {
      int n;
      if(w.size() != 2 || !to_int(w[1], n) || n <= 0)
        return error(here, "'" + key + "' takes a positive count");
      std::vector<std::vector<double>> rows;
      const int first = line_no;
      const std::string e = block(n, key == "points" ? 2 : 4, rows);
      if(!e.empty()) return r;
      int at = first;
      for(const auto &row : rows) {
        // the line each row came from, for the messages about quads
        while(at < (int)lines.size() && lines[at].empty()) at++;
        at++;
        if(key == "points")
          p.points.emplace_back(row[0], row[1]);
        else {
          std::array<int, 4> q;
          for(int k = 0; k < 4; k++) {
            // (a double beyond int's range must not be converted: undefined behaviour)
            if(!(std::abs(row[k]) < 1e9) || row[k] != std::floor(row[k]))
              return error(at, "vertex ids are integers");
            q[k] = (int)row[k];
          }
          p.quads.push_back(q);
          quad_line.push_back(at);
        }
      }
    }
    else if(key == "boundary") {
      if(!integers(1) || ints.empty()) return error(here, "'boundary' takes vertex ids");
      p.boundary = ints;
    }
    else if(key == "corners") {
      if(!(w.size() == 2 && w[1] == "none") && !integers(1))
        return error(here, "'corners' takes vertex ids, or 'none'");
      corner_ids = (w.size() == 2 && w[1] == "none") ? std::vector<int>() : ints;
    }
    else if(key == "chords") {
      if(w.size() != 2 || !to_int(w[1], chords) || chords <= 0)
        return error(here, "'chords' takes a positive count");
    }
    else if(key == "w") {
      if(!integers(1) || ints.empty()) return error(here, "'w' takes one integer per chord");
      w_rows.push_back(ints);
      w_lines.push_back(here);
    }
    else if(key == "mirror") {
      if(w.size() != 2 || (w[1] != "yes" && w[1] != "no"))
        return error(here, "'mirror' takes yes or no");
      r.mirror = w[1] == "yes";
    }
    else
      return error(here, "unknown keyword '" + key + "'");
  }

  for(const char *required : {"pattern", "points", "boundary", "corners", "quads", "chords"})
    if(!seen.count(required))
      return error(line_no, std::string("'") + required + "' is missing");
  if(w_rows.empty()) return error(line_no, "'w' rows are missing (one per side)");

  // corners: vertex ids on the loop, in loop order, stored as positions
  for(std::size_t i = 0; i < corner_ids.size(); i++) {
    int position = -1;
    for(std::size_t k = 0; k < p.boundary.size(); k++)
      if(p.boundary[k] == corner_ids[i]) position = (int)k;
    if(position < 0)
      return error(seen["corners"],
                   "corner " + std::to_string(corner_ids[i]) + " is not on the boundary");
    if(!p.corners.empty() && position <= p.corners.back())
      return error(seen["corners"], "corners must follow the boundary's order");
    p.corners.push_back(position);
  }

  const PatternError e = complete_pattern(p);
  if(!e.message.empty()) {
    const int line = e.quad >= 0 ? quad_line[e.quad] : seen["quads"];
    return error(line, (e.quad >= 0 ? "quad " + std::to_string(e.quad) + ": " : "") +
                         e.message);
  }
  if(chords != p.chord_count)
    return error(seen["chords"], "the layout has " + std::to_string(p.chord_count) +
                                   " chords, the file says " + std::to_string(chords));
  if((int)w_rows.size() != p.side_count())
    return error(w_lines.back(), "the pattern has " + std::to_string(p.side_count()) +
                                   " sides, the file gives " +
                                   std::to_string(w_rows.size()) + " 'w' rows");
  for(int i = 0; i < p.side_count(); i++)
    if(w_rows[i] != p.w[i]) {
      std::string found;
      for(int v : p.w[i]) found += " " + std::to_string(v);
      return error(w_lines[i], "side " + std::to_string(i + 1) +
                                 ": the layout's chords give w =" + found);
    }
  return r;
}

namespace {

  void add(CatalogueReading &c, PatternReading &&r, std::set<std::string> &names,
           const std::string &origin)
  {
    if(!r.error.empty()) {
      c.errors.push_back(r.error);
      return;
    }
    if(!names.insert(r.pattern.name).second) {
      c.errors.push_back(origin + ": a pattern named '" + r.pattern.name + "' exists already");
      return;
    }
    if(r.mirror) {
      PatternError e;
      Pattern m = mirrored(r.pattern, &e);
      if(!e.message.empty()) {
        c.errors.push_back(origin + ": pattern '" + r.pattern.name +
                           "': its mirror image is not valid: " + e.message);
        return;
      }
      c.catalogue.patterns.push_back(std::move(m));
    }
    c.catalogue.patterns.push_back(std::move(r.pattern));
  }

}  // namespace

CatalogueReading read_pattern_files(const std::vector<std::string> &paths)
{
  CatalogueReading c;
  std::set<std::string> names;
  for(const std::string &path : paths) {
    std::ifstream in(path);
    if(!in) {
      c.errors.push_back(path + ": cannot be read");
      continue;
    }
    add(c, read_pattern(in, path), names, path);
  }
  return c;
}

CatalogueReading builtin_patterns()
{
  CatalogueReading c;
  std::set<std::string> names;
  for(int k = 0; k < detail::embedded_pattern_file_count; k++) {
    const std::string origin = std::string("patterns/") + detail::embedded_pattern_files[k].name;
    std::istringstream in(detail::embedded_pattern_files[k].text);
    add(c, read_pattern(in, origin), names, origin);
  }
  return c;
}

}  // namespace quadflow
