// The report page. Pixel art stays sharp when the browser scales it up (image-rendering:
// pixelated), so a student can see single wrong pixels in the crops.
#include "pipeline/grader/html_report.hpp"

#include <cstdio>

#include "pipeline/grader/data_url.hpp"
#include "pipeline/grader/text_format.hpp"

namespace pipette::grader {
namespace {

const char* kStyle = R"(<style>
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 70em; color: #222; }
table { border-collapse: collapse; } td, th { padding: 0.25em 0.8em; border-bottom: 1px solid #ddd; text-align: left; }
.passed { color: #17692e; } .failed, .error { color: #a11; } .not_run { color: #777; }
section { border: 1px solid #ccc; border-radius: 6px; padding: 0.5em 1em; margin: 1em 0; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; white-space: pre-wrap; }
figure { display: inline-block; margin: 0.4em; vertical-align: top; }
figure img { image-rendering: pixelated; max-width: 32em; border: 1px solid #999; }
figcaption { font-size: 0.9em; color: #555; }
</style>)";

std::string summaryTable(const SubmissionResult& r, const OutputOptions& o) {
  std::string html = "<table><tr><th>test</th><th>status</th><th>points</th></tr>\n";
  for (size_t i = 0; i < r.tests.size(); ++i) {
    TestOutcome t = visibleOutcome(r.tests[i], o);
    html += "<tr><td><a href=\"#test-" + std::to_string(i + 1) + "\">" + escapeHtml(t.name) + "</a></td><td class=\"" +
            testStatusName(t.status) + "\">" + testStatusName(t.status) + "</td><td>" + formatNumber(t.score) + " / " +
            formatNumber(t.maxScore) + "</td></tr>\n";
  }
  return html + "</table>\n";
}

std::string testSection(const TestOutcome& t, size_t index) {
  std::string html = "<section id=\"test-" + std::to_string(index + 1) + "\"><h2>" + escapeHtml(t.name) + " <span class=\"" +
                     testStatusName(t.status) + "\">" + testStatusName(t.status) + "</span> " + formatNumber(t.score) + " / " +
                     formatNumber(t.maxScore) + "</h2>\n";
  std::string text = feedbackText(t);
  if (!text.empty()) html += "<pre>" + escapeHtml(text) + "</pre>\n";
  if (!t.images.empty()) html += "<div class=\"images\">\n";
  for (const LabeledImage& image : t.images)
    html += "<figure><img alt=\"" + escapeHtml(image.label) + "\" src=\"" + pngDataUrl(image.image) + "\" width=\"" +
            std::to_string(image.image.width) + "\" height=\"" + std::to_string(image.image.height) + "\"><figcaption>" +
            escapeHtml(image.label) + "</figcaption></figure>\n";
  if (!t.images.empty()) html += "</div>\n";
  return html + "</section>\n";
}

}  // namespace

std::string htmlReport(const SubmissionResult& r, const OutputOptions& o) {
  std::string title = escapeHtml(r.assignment + ": " + r.submission);
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + title + "</title>\n" + kStyle +
                     "\n</head><body>\n<h1>" + title + "</h1>\n<p>Score: <b>" + formatNumber(r.score) + " / " + formatNumber(r.maxScore) +
                     "</b></p>\n";
  if (!r.formatErrors.empty()) {
    html += "<h2 class=\"error\">Could not be graded as it is</h2>\n<pre>";
    for (const std::string& e : r.formatErrors) html += escapeHtml(e) + "\n";
    html += "</pre>\n";
  }
  html += summaryTable(r, o);
  for (size_t i = 0; i < r.tests.size(); ++i) html += testSection(visibleOutcome(r.tests[i], o), i);
  return html + "</body></html>\n";
}

}  // namespace pipette::grader
