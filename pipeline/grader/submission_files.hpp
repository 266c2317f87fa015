// Reading a submission's files, and refusing what a hostile one could do with them: a file
// that is missing, a symbolic link (it could point at the grader's secrets), a device or
// folder, a file over the assignment's size limit, or one with a NUL byte (not text). The
// contents are read once, here; nothing of the submission is opened again later.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "pipeline/grader/assignment.hpp"

namespace pipette::grader {

struct SubmissionFiles {
  std::string dir;
  std::map<std::string, std::string> contents;  // file name -> text
  std::vector<std::string> errors;              // one line each, naming the file
  bool complete() const { return errors.empty(); }
};

SubmissionFiles readSubmissionFiles(const Assignment& assignment, const std::string& dir);

}  // namespace pipette::grader
