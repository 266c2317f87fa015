// The result of a submission written for each reader: plain text for a terminal, Pipette's own
// JSON (complete; what batches and --merge read back), and the three course platforms'
// schemas (docs/autograding.md, ../shared/reference.md "Grader output formats"). Each format
// is one .cpp file named after it.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/grader/grade_result.hpp"

namespace pipette::grader {

enum class OutputFormat { Text, Json, Gradescope, PrairieLearn, Classroom };
// "text", "json", "gradescope", "prairielearn", "classroom"; nullopt-like false when unknown.
bool parseOutputFormat(const std::string& name, OutputFormat& out);

struct OutputOptions {
  // Write for the student: tests that are not `visible` keep their points but not their
  // details (platforms with their own visibility, Gradescope, get it passed instead).
  bool student = false;
  // Data URLs of images go into the formats that show them up to this many bytes in all, so a
  // result stays inside the platform's size limit (PrairieLearn: 1 MB for the whole file).
  size_t imageBudget = 600 * 1024;
};

std::string formatText(const SubmissionResult& r, const OutputOptions& o);
nlohmann::ordered_json toJson(const SubmissionResult& r);       // json_output.cpp
SubmissionResult fromJson(const nlohmann::json& j);              // the inverse, without images
nlohmann::ordered_json toGradescope(const SubmissionResult& r, const OutputOptions& o);
nlohmann::ordered_json toPrairieLearn(const SubmissionResult& r, const OutputOptions& o);
nlohmann::ordered_json toClassroom(const SubmissionResult& r, const OutputOptions& o);
// The chosen format as the bytes to write (JSON formats indented by two, newline-terminated).
std::string formatResult(const SubmissionResult& r, OutputFormat f, const OutputOptions& o);

// What a student may see of a test under `o`: the test itself, or a copy without details.
TestOutcome visibleOutcome(const TestOutcome& t, const OutputOptions& o);
// The test's feedback as one text block: summary, then details.
std::string feedbackText(const TestOutcome& t);

}  // namespace pipette::grader
