// Assignment files: the hand-written TOML an instructor gives `pipette grade`
// (docs/autograding.md), read with toml++ in the style of the scene files: every unknown
// key, wrong type, bad value, missing file and broken dependency is an AssignmentError with
// the file, line and column.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>

#include "pipeline/grader/assignment.hpp"

namespace pipette::grader {

// what(): "assignment.toml:12:5: error: ..." (the form compilers use).
class AssignmentError : public std::runtime_error {
 public:
  AssignmentError(const std::string& file, int line, int column, const std::string& message);
  int line() const { return line_; }

 private:
  int line_;
};

// Parses `text` as the assignment file `path`; relative paths resolve against its folder,
// and the files they name must exist.
Assignment parseAssignment(std::string_view text, const std::string& path);
Assignment loadAssignmentFile(const std::string& path);

}  // namespace pipette::grader
