// Trace comparison. The student's steps are walked in order, and the n-th assignment of a
// name is compared with the reference's n-th assignment of the same name (a running sum is
// assigned several times), so the first difference is the one nearest the start of the
// student's computation.
#include "pipeline/grader/trace_analysis.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

namespace pipette::grader {
namespace {

bool near(double a, double b, double tolerance) { return std::fabs(a - b) <= tolerance * std::max(1.0, std::fabs(b)); }

double length(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

}  // namespace

std::vector<double> parseGlslValue(const std::string& value) {
  std::vector<double> out;
  size_t i = 0;
  while (i < value.size()) {
    unsigned char c = static_cast<unsigned char>(value[i]);
    if (std::isalpha(c) || c == '_') {  // a type name (vec3), true/false, or nan/inf
      size_t start = i;
      while (i < value.size() && (std::isalnum(static_cast<unsigned char>(value[i])) || value[i] == '_')) ++i;
      std::string word = value.substr(start, i - start);
      if (word == "true" || word == "false") out.push_back(word == "true" ? 1.0 : 0.0);
      if (word == "nan" || word == "NaN") out.push_back(NAN);
      if (word == "inf" || word == "Inf") out.push_back(INFINITY);  // "-inf" is read whole by strtod
      continue;
    }
    char* end = nullptr;
    double v = std::strtod(value.c_str() + i, &end);
    if (end != value.c_str() + i && (std::isdigit(c) || c == '-' || c == '+' || c == '.')) {
      out.push_back(v);
      i = size_t(end - value.c_str());
    } else {
      ++i;
    }
  }
  return out;
}

std::string guessCause(const std::vector<double>& e, const std::vector<double>& g) {
  if (e.size() != g.size() || e.size() < 2) return "";  // the guesses are about vectors
  const double le = length(e), lg = length(g);
  if (std::fabs(le - 1.0) < 0.02 && std::fabs(lg - 1.0) > 0.02 && lg > 0) {
    bool parallel = true;
    for (size_t i = 0; i < e.size(); ++i) parallel = parallel && near(g[i] / lg, e[i], 0.02);
    return parallel ? "not normalized?" : "not normalized, and pointing elsewhere?";
  }
  bool negated = true;
  for (size_t i = 0; i < e.size(); ++i) negated = negated && near(g[i], -e[i], 1e-3);
  if (negated) return "negated?";
  if (le > 1e-6 && lg > 1e-6) {
    double k = lg / le;
    bool scaled = true;
    for (size_t i = 0; i < e.size(); ++i) scaled = scaled && near(g[i], k * e[i], 1e-3);
    char buf[48];
    std::snprintf(buf, sizeof buf, "scaled by %.2f?", k);
    if (scaled) return buf;
  }
  std::vector<double> se = e, sg = g;
  std::sort(se.begin(), se.end()), std::sort(sg.begin(), sg.end());
  bool permuted = true;
  for (size_t i = 0; i < se.size(); ++i) permuted = permuted && near(se[i], sg[i], 1e-3);
  return permuted ? "components swapped?" : "";
}

std::string describeFirstNan(const std::vector<TraceStep>& trace) {
  for (const TraceStep& s : trace)
    if (s.nan)
      return s.file + ":" + std::to_string(s.line) + ": `" + (s.variable.empty() ? std::string("a value") : s.variable) +
             "` is " + s.value + " (the first NaN in the trace)";
  return "";
}

std::string describeFirstDifference(const std::vector<TraceStep>& student, const std::vector<TraceStep>& reference,
                                    float tolerance) {
  std::map<std::string, std::vector<const TraceStep*>> assigned;
  for (const TraceStep& s : reference)
    if (!s.variable.empty()) assigned[s.variable].push_back(&s);
  std::map<std::string, size_t> seen;  // how many times the student assigned each name so far
  for (const TraceStep& s : student) {
    if (s.variable.empty()) continue;
    auto it = assigned.find(s.variable);
    size_t n = seen[s.variable]++;
    if (it == assigned.end() || n >= it->second.size()) continue;
    const TraceStep& ref = *it->second[n];
    std::vector<double> e = parseGlslValue(ref.value), g = parseGlslValue(s.value);
    bool same = e.size() == g.size();
    for (size_t i = 0; same && i < e.size(); ++i) same = near(g[i], e[i], tolerance);
    if (same) continue;
    std::string cause = guessCause(e, g);
    return "`" + s.variable + "` differs at " + s.file + ":" + std::to_string(s.line) + ": expected " + ref.value + ", got " +
           s.value + (cause.empty() ? "" : ": " + cause);
  }
  return "";
}

std::string formatTrace(const std::vector<TraceStep>& trace, size_t maxLines) {
  std::string out;
  for (size_t i = 0; i < trace.size() && i < maxLines; ++i) {
    const TraceStep& s = trace[i];
    out += "  " + s.file + ":" + std::to_string(s.line) + "  " + (s.variable.empty() ? "" : s.variable + " = ") + s.value +
           (s.nan ? "   <-- NaN" : "") + "\n";
  }
  if (trace.size() > maxLines) out += "  ... " + std::to_string(trace.size() - maxLines) + " more steps\n";
  return out;
}

}  // namespace pipette::grader
