// What each scene test compares with, computed once per assignment and reused for every
// submission: the reference solution rendered through the test's scene, or the reference
// PNG. A reference that does not compile or render, a scene file with a mistake, or a scene
// that uses none of the submission's files is the instructor's error, reported with the file
// and line before any submission is graded.
#pragma once
#include <map>
#include <stdexcept>
#include <string>

#include "pipeline/grader/assignment.hpp"
#include "pipeline/grader/image.hpp"

namespace pipette::grader {

class ReferenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ReferenceImages {
 public:
  // Renders or reads every test's reference; throws ReferenceError.
  explicit ReferenceImages(const Assignment& assignment);
  // The test's expected image, or nullptr for tests that compare none (compile, probes, ...).
  const Image* find(const std::string& testName) const;
  // The reference solution's files (empty without one), for tracing the reference.
  const std::map<std::string, std::string>& referenceFiles() const { return referenceFiles_; }

 private:
  std::map<std::string, Image> images_;
  std::map<std::string, std::string> referenceFiles_;
};

}  // namespace pipette::grader
