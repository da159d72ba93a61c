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

namespace {

  // One pattern file read keyword by keyword, then checked against its layout; each step
  // returns false with the reading's error set.
  class PatternFileReader {
  public:
    PatternFileReader(const PatternFileReader &) = delete;
    PatternFileReader(std::istream &in, const std::string &origin) : origin_(origin)
    {
      for(std::string line; std::getline(in, line);) lines_.push_back(words(line));
    }

    PatternReading read()
    {
      while(line_no_ < (int)lines_.size()) {
        const std::vector<std::string> w = lines_[line_no_++];
        if(!w.empty() && !keyword(w)) return r_;
      }
      if(required() && corners()) layout();  // each step sets the error it stops at
      return r_;
    }

  private:
    bool error(int line, const std::string &what)
    {
      r_.error = origin_ + ":" + std::to_string(line) + ": " + what;
      return false;
    }

    // the integers of w from word `from` on, into ints_; false when one is not an integer
    bool integers(const std::vector<std::string> &w, std::size_t from)
    {
      ints_.clear();
      for(std::size_t k = from; k < w.size(); k++) {
        int v;
        if(!to_int(w[k], v)) return false;
        ints_.push_back(v);
      }
      return true;
    }

    bool keyword(const std::vector<std::string> &w);
    bool block(std::size_t count, std::size_t width, std::vector<std::vector<double>> &rows);
    bool points_or_quads(const std::vector<std::string> &w, int here);
    bool quad(const std::vector<double> &row, int at);
    bool required();
    bool corners();
    bool layout();

    std::string origin_;
    std::vector<std::vector<std::string>> lines_;  // by line number - 1
    int line_no_ = 0;
    PatternReading r_;
    Pattern &p_ = r_.pattern;
    std::map<std::string, int> seen_;  // keyword -> line
    std::vector<int> ints_;
    std::vector<int> quad_line_, corner_ids_;
    std::vector<std::vector<int>> w_rows_;
    std::vector<int> w_lines_;
    int chords_ = -1;
  };

  // Reads `count` lines of `width` numbers after the keyword's line.
  bool PatternFileReader::block(std::size_t count, std::size_t width,
                                std::vector<std::vector<double>> &rows)
  {
    for(std::size_t k = 0; k < count; k++) {
      std::vector<std::string> w;
      while(line_no_ < (int)lines_.size() && (w = lines_[line_no_]).empty()) line_no_++;
      if(line_no_ >= (int)lines_.size())
        return error(line_no_, "the file ends " + std::to_string(count - k) +
                                 " lines too early");
      line_no_++;
      if(w.size() != width)
        return error(line_no_, "expected " + std::to_string(width) + " numbers, found " +
                                 std::to_string(w.size()));
      rows.emplace_back();
      for(const auto &s : w) {
        double v;
        if(!to_double(s, v)) return error(line_no_, "not a number: " + s);
        rows.back().push_back(v);
      }
    }
    return true;
  }

  bool PatternFileReader::quad(const std::vector<double> &row, int at)
  {
    std::array<int, 4> q;
    for(int k = 0; k < 4; k++) {
      // (a double beyond int's range must not be converted: undefined behaviour)
      if(!(std::abs(row[k]) < 1e9) || row[k] != std::floor(row[k]))
        return error(at, "vertex ids are integers");
      q[k] = (int)row[k];
    }
    p_.quads.push_back(q);
    quad_line_.push_back(at);
    return true;
  }

  bool PatternFileReader::points_or_quads(const std::vector<std::string> &w, int here)
  {
    const std::string &key = w[0];
    int n;
    if(w.size() != 2 || !to_int(w[1], n) || n <= 0)
      return error(here, "'" + key + "' takes a positive count");
    std::vector<std::vector<double>> rows;
    const int first = line_no_;
    if(!block(n, key == "points" ? 2 : 4, rows)) return false;
    int at = first;
    for(const auto &row : rows) {
      // the line each row came from, for the messages about quads
      while(at < (int)lines_.size() && lines_[at].empty()) at++;
      at++;
      if(key == "points")
        p_.points.emplace_back(row[0], row[1]);
      else if(!quad(row, at))
        return false;
    }
    return true;
  }

  bool PatternFileReader::keyword(const std::vector<std::string> &w)
  {
    const std::string &key = w[0];
    const int here = line_no_;
    static const std::set<std::string> repeatable = {"w"};
    if(!repeatable.count(key) && seen_.count(key))
      return error(here, "'" + key + "' given twice (first on line " +
                           std::to_string(seen_[key]) + ")");
    seen_[key] = here;
    if(key == "pattern") {
      if(w.size() != 2) return error(here, "'pattern' takes one name");
      p_.name = w[1];
    }
    else if(key == "source") {
      for(std::size_t k = 1; k < w.size(); k++) p_.source += (k > 1 ? " " : "") + w[k];
    }
    else if(key == "points" || key == "quads")
      return points_or_quads(w, here);
    else if(key == "boundary") {
      if(!integers(w, 1) || ints_.empty()) return error(here, "'boundary' takes vertex ids");
      p_.boundary = ints_;
    }
    else if(key == "corners") {
      const bool none = w.size() == 2 && w[1] == "none";
      if(!none && !integers(w, 1)) return error(here, "'corners' takes vertex ids, or 'none'");
      corner_ids_ = none ? std::vector<int>() : ints_;
    }
    else if(key == "chords") {
      if(w.size() != 2 || !to_int(w[1], chords_) || chords_ <= 0)
        return error(here, "'chords' takes a positive count");
    }
    else if(key == "w") {
      if(!integers(w, 1) || ints_.empty())
        return error(here, "'w' takes one integer per chord");
      w_rows_.push_back(ints_);
      w_lines_.push_back(here);
    }
    else if(key == "mirror") {
      if(w.size() != 2 || (w[1] != "yes" && w[1] != "no"))
        return error(here, "'mirror' takes yes or no");
      r_.mirror = w[1] == "yes";
    }
    else
      return error(here, "unknown keyword '" + key + "'");
    return true;
  }

  bool PatternFileReader::required()
  {
    for(const char *required : {"pattern", "points", "boundary", "corners", "quads", "chords"})
      if(!seen_.count(required))
        return error(line_no_, std::string("'") + required + "' is missing");
    if(w_rows_.empty()) return error(line_no_, "'w' rows are missing (one per side)");
    return true;
  }

  // corners: vertex ids on the loop, in loop order, stored as positions
  bool PatternFileReader::corners()
  {
    for(std::size_t i = 0; i < corner_ids_.size(); i++) {
      int position = -1;
      for(std::size_t k = 0; k < p_.boundary.size(); k++)
        if(p_.boundary[k] == corner_ids_[i]) position = (int)k;
      if(position < 0)
        return error(seen_["corners"],
                     "corner " + std::to_string(corner_ids_[i]) + " is not on the boundary");
      if(!p_.corners.empty() && position <= p_.corners.back())
        return error(seen_["corners"], "corners must follow the boundary's order");
      p_.corners.push_back(position);
    }
    return true;
  }

  // the layout completed, and the file's chord count and w rows checked against it
  bool PatternFileReader::layout()
  {
    const PatternError e = complete_pattern(p_);
    if(!e.message.empty()) {
      const int line = e.quad >= 0 ? quad_line_[e.quad] : seen_["quads"];
      return error(line, (e.quad >= 0 ? "quad " + std::to_string(e.quad) + ": " : "") +
                           e.message);
    }
    if(chords_ != p_.chord_count)
      return error(seen_["chords"], "the layout has " + std::to_string(p_.chord_count) +
                                      " chords, the file says " + std::to_string(chords_));
    if((int)w_rows_.size() != p_.side_count())
      return error(w_lines_.back(), "the pattern has " + std::to_string(p_.side_count()) +
                                      " sides, the file gives " +
                                      std::to_string(w_rows_.size()) + " 'w' rows");
    for(int i = 0; i < p_.side_count(); i++)
      if(w_rows_[i] != p_.w[i]) {
        std::string found;
        for(int v : p_.w[i]) found += " " + std::to_string(v);
        return error(w_lines_[i], "side " + std::to_string(i + 1) +
                                    ": the layout's chords give w =" + found);
      }
    return true;
  }

}  // namespace

PatternReading read_pattern(std::istream &in, const std::string &origin)
{
  return PatternFileReader(in, origin).read();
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
