#pragma once
// Obstacle changes of the grid benchmarks (RockSample, Tag) in TAPIR's change-file format
// (Kurniawati & Yadav 2016, § 6; TAPIR's problems/*/changes/*.txt):
//
//   t STEP : COUNT
//   Add Obstacles: (r0, c0) (r1, c1)        COUNT such lines; the inclusive rectangle of rows
//   Remove Obstacles: (r0, c0) (r1, c1)     r0..r1 and columns c0..c1 becomes blocked / free
//
// A change at STEP is applied before planning step STEP (steps counted from 0), both to the world
// and, depending on the change handling, to the solver's model. An obstacle cell cannot be
// entered: a move into it leaves the agent in place (an agent inside a new obstacle may leave it).
// How (row, column) maps to a problem's cells is the problem's business (rock_sample.hpp, tag.hpp).

#include <cctype>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "crossplan/core/error.hpp"

namespace crossplan::pomdp::problems {

struct GridChange {
  bool add = true;  // add obstacles (else remove them)
  int row0 = 0;
  int column0 = 0;
  int row1 = 0;  // inclusive
  int column1 = 0;
};

// step -> the changes applied before planning that step, in file order.
using ChangeSchedule = std::map<int, std::vector<GridChange>>;

namespace detail {

// A strict little scanner over one line: literal words and punctuation, non-negative integers.
class LineScanner {
 public:
  LineScanner(const std::string& line, const std::string& where) : line_(line), where_(where) {}

  void expect(const std::string& literal) {
    skip_spaces();
    if (line_.compare(pos_, literal.size(), literal) != 0) {
      fail("expected '" + literal + "'");
    }
    pos_ += literal.size();
  }
  bool accept(const std::string& literal) {
    skip_spaces();
    if (line_.compare(pos_, literal.size(), literal) == 0) {
      pos_ += literal.size();
      return true;
    }
    return false;
  }
  int integer() {
    skip_spaces();
    const std::size_t start = pos_;
    while (pos_ < line_.size() && std::isdigit(static_cast<unsigned char>(line_[pos_]))) {
      ++pos_;
    }
    if (pos_ == start || pos_ - start > 6) {
      fail("expected a non-negative integer (at most 6 digits)");
    }
    return std::stoi(line_.substr(start, pos_ - start));
  }
  void end() {
    skip_spaces();
    if (pos_ != line_.size()) {
      fail("unexpected '" + line_.substr(pos_) + "'");
    }
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw core::Error(where_ + ": " + why + " in '" + line_ + "'");
  }

 private:
  void skip_spaces() {
    while (pos_ < line_.size() && std::isspace(static_cast<unsigned char>(line_[pos_]))) {
      ++pos_;
    }
  }
  const std::string& line_;
  std::string where_;
  std::size_t pos_ = 0;
};

}  // namespace detail

// Parses a change file; `name` (e.g. the path) prefixes errors ("changes.txt:3: ..."). Blank
// lines are skipped. Throws core::Error on anything else that is not the format above, on a
// step given twice or out of order, or on a rectangle with row1 < row0 or column1 < column0.
inline ChangeSchedule parse_changes(std::istream& in, const std::string& name) {
  ChangeSchedule schedule;
  std::string line;
  int line_number = 0;
  int pending = 0;  // change lines still expected after the last "t" line
  int step = -1;
  const auto blank = [](const std::string& s) {
    for (char c : s) {
      if (!std::isspace(static_cast<unsigned char>(c))) {
        return false;
      }
    }
    return true;
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (blank(line)) {
      continue;
    }
    detail::LineScanner scan(line, name + ":" + std::to_string(line_number));
    if (pending == 0) {
      scan.expect("t");
      const int next_step = scan.integer();
      scan.expect(":");
      pending = scan.integer();
      scan.end();
      if (next_step <= step) {
        scan.fail("steps must increase (after step " + std::to_string(step) + ")");
      }
      if (pending < 1) {
        scan.fail("a step needs at least one change");
      }
      step = next_step;
      schedule[step];
      continue;
    }
    GridChange change;
    if (scan.accept("Add")) {
      change.add = true;
    } else if (scan.accept("Remove")) {
      change.add = false;
    } else {
      scan.fail("expected 'Add Obstacles:' or 'Remove Obstacles:'");
    }
    scan.expect("Obstacles");
    scan.expect(":");
    scan.expect("(");
    change.row0 = scan.integer();
    scan.expect(",");
    change.column0 = scan.integer();
    scan.expect(")");
    scan.expect("(");
    change.row1 = scan.integer();
    scan.expect(",");
    change.column1 = scan.integer();
    scan.expect(")");
    scan.end();
    if (change.row1 < change.row0 || change.column1 < change.column0) {
      scan.fail("the second corner must not be above or left of the first");
    }
    schedule[step].push_back(change);
    --pending;
  }
  if (pending > 0) {
    throw core::Error(name + ": the file ends with " + std::to_string(pending) +
                      " change line(s) of step " + std::to_string(step) + " missing");
  }
  return schedule;
}

}  // namespace crossplan::pomdp::problems
