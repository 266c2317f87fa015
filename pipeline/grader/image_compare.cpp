// Judging images: metric, credit, words and pictures.
#include "pipeline/grader/image_compare.hpp"

#include <cmath>
#include <cstdio>

#include "pipeline/grader/difference_hints.hpp"
#include "pipeline/grader/flip_metric.hpp"
#include "pipeline/grader/mismatch.hpp"
#include "pipeline/grader/scoring.hpp"
#include "pipeline/grader/ssim_metric.hpp"
#include "pipeline/grader/tolerance_metric.hpp"

namespace pipette::grader {
namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// The metric's value and its summary line.
double measure(const Comparison& c, const Image& expected, const Image& actual, const ToleranceResult& tol,
               Plane& errorShown, std::string& summary) {
  switch (c.metric) {
    case MetricKind::Ssim: {
      SsimResult s = computeSsim(expected, actual);
      errorShown = s.map;
      for (float& v : errorShown.values) v = 1.0f - v;
      summary = format("SSIM %.4f (full credit from %.4f)", s.mean, c.fullCredit);
      return s.mean;
    }
    case MetricKind::Flip: {
      float ppd = c.pixelsPerDegree > 0 ? c.pixelsPerDegree : defaultPixelsPerDegree();
      FlipResult f = computeFlip(expected, actual, ppd);
      errorShown = f.errorMap;
      summary = format("mean FLIP error %.4f (full credit up to %.4f)", f.mean, c.fullCredit);
      return f.mean;
    }
    default: {
      errorShown = tol.maxChannelDifference;
      double fraction = tol.fractionDiffering();
      summary = format("%.2f%% of the pixels differ by more than %.0f/255 (full credit up to %.2f%%)", 100.0 * fraction,
                       std::round(c.tolerance * 255.0f), 100.0 * c.fullCredit);
      return fraction;
    }
  }
}

std::string describe(const Explanation& e, const Comparison& c) {
  if (!e.region) return "";
  const MismatchRegion& r = *e.region;
  std::string out = format("%.0f of %.0f pixels differ by more than %.0f/255", double(r.pixels), double(r.total),
                           std::round(c.tolerance * 255.0f));
  out += format(", within x %.0f..%.0f", r.left, r.right) + format(", y %.0f..%.0f (from the bottom-left, as gl_FragCoord).\n", r.bottom, r.top);
  if (!e.worstPixels.empty()) out += "Worst pixels:\n";
  for (const PixelSample& p : e.worstPixels)
    out += format("  (%.0f, %.0f): ", p.x, p.y) + "expected " + formatColor(p.expected) + ", got " + formatColor(p.actual) + "\n";
  return out;
}

}  // namespace

std::string formatColor(glm::vec4 c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f, %.2f)", c.r, c.g, c.b, c.a);
  return buf;
}

ImageVerdict judgeImage(const Comparison& c, const Image& expected, const Image& actual) {
  ImageVerdict v;
  ToleranceResult tol = compareWithTolerance(expected, actual, c.tolerance, c.compareAlpha);
  Plane shown;
  v.value = measure(c, expected, actual, tol, shown, v.summary);
  v.credit = creditFor(c, v.value);
  v.explanation.region = findMismatch(tol.maxChannelDifference, c.tolerance);
  v.explanation.worstPixels = worstPixels(expected, actual, tol.maxChannelDifference);
  v.details = describe(v.explanation, c);
  if (v.credit < 1.0)
    for (const std::string& hint : differenceHints(expected, actual, tol.maxChannelDifference, c.tolerance)) v.details += hint + "\n";
  v.images.push_back({"expected", expected});
  v.images.push_back({"actual", actual});
  // Differences are small numbers: a quarter of the range already shows as white.
  v.images.push_back({"difference", heatImage(shown, c.metric == MetricKind::Flip ? 1.0f : 0.25f)});
  if (v.explanation.region && !v.explanation.worstPixels.empty())
    v.images.push_back({"worst pixel, expected | actual (8x)", cropPair(expected, actual, v.explanation.worstPixels[0], 24, 8)});
  return v;
}

ImageVerdict judgeProbes(const Comparison& c, const std::vector<Probe>& probes, const Image& actual) {
  ImageVerdict v;
  size_t failed = 0;
  for (const Probe& p : probes) {
    bool inside = p.x < actual.width && p.y < actual.height;
    glm::vec4 got = inside ? actual.at(p.x, actual.height - 1 - p.y) : glm::vec4(NAN);
    bool ok = inside;
    for (int k = 0; k < (p.rgba ? 4 : 3) && ok; ++k) ok = std::fabs(got[k] - p.color[k]) <= p.tolerance + 0.5f / 255.0f;
    if (ok) continue;
    ++failed;
    v.details += format("probe at (%.0f, %.0f)", p.x, p.y) + format(" (line %.0f): expected ", p.line) + formatColor(p.color) +
                 (inside ? ", got " + formatColor(got) : std::string(", which is outside the image")) + "\n";
    if (inside) v.explanation.worstPixels.push_back({p.x, p.y, p.color, got});
  }
  v.value = probes.empty() ? 0.0 : double(failed) / double(probes.size());
  v.credit = creditFor(c, v.value);
  v.summary = format("%.0f of %.0f probes match", double(probes.size() - failed), double(probes.size()));
  v.images.push_back({"actual", actual});
  return v;
}

}  // namespace pipette::grader
