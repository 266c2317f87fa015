// Counts the renderer keeps (DrawStats) turned into warnings a student can act on, naming the
// shader and, where there is one, the line to look at.
#include "pipeline/scene/picture_warnings.hpp"

#include "frontend/source_text.hpp"

namespace pipette::pipeline {

namespace fe = pipette::frontend;

std::pair<int, int> findPositionWrite(const std::string& text) {
  fe::SourceText source(text);
  for (int line = 1; line <= source.lineCount(); ++line) {
    std::string_view l = source.line(line);
    int column = fe::findWordColumn(l, "gl_Position");
    if (column <= 0) continue;
    // gl_Position, gl_Position.xy or gl_Position[i], then a single '=' (not ==).
    size_t at = l.find('=', size_t(column - 1));
    if (at != std::string_view::npos && (at + 1 >= l.size() || l[at + 1] != '=')) return {line, column};
  }
  return {0, 0};
}

namespace {

fe::Diagnostic warningIn(const fe::CompiledShader& shader, int line, int column, std::string message) {
  fe::Diagnostic d;
  d.severity = fe::Severity::Warning;
  d.file = shader.path;
  d.line = line, d.column = column;
  if (line > 0) d.sourceLineText = std::string(fe::SourceText(shader.sourceText).line(line));
  d.message = std::move(message);
  return d;
}

std::string plural(uint64_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// Nothing reached a pixel: clip space is where a vertex shader goes wrong most (a matrix left
// at 0 puts every vertex at the origin with w = 0, which is outside), so the warning points at
// the line that writes gl_Position; culling and zero-area triangles are the other causes.
fe::Diagnostic nothingDrawnWarning(const DrawnObject& o) {
  const DrawStats& s = o.stats;
  const fe::CompiledShader& vs = *o.vertexShader;
  auto [line, column] = findPositionWrite(vs.sourceText);
  std::string message;
  if (s.primitivesOutside == s.primitivesAssembled) {
    message = "every one of the " + plural(s.primitivesAssembled, "primitive") +
              " is outside the view volume (clipped away), so the draw drew nothing: check what gl_Position gets "
              "(the matrices, and w > 0 in front of the camera)";
  } else {
    message = "none of the " + plural(s.primitivesAssembled, "primitive") + " covers a pixel (" +
              std::to_string(s.primitivesOutside) + " outside the view volume, the others " +
              (o.cullMode != CullMode::None ? "culled as back- or front-facing, " : "") +
              "too small or of zero area), so the draw drew nothing";
    if (o.cullMode != CullMode::None) message += ": is the winding of the triangles, or the cull mode, what you meant?";
  }
  if (vs.path.starts_with("<")) return warningIn(*o.fragmentShader, 0, 0, message);
  return warningIn(vs, line, column, message);
}

fe::Diagnostic nonFiniteWarning(const DrawnObject& o, uint32_t imageHeight, const std::string& debugCommand) {
  const DrawStats& s = o.stats;
  // The renderer's y is GL's (up from the bottom row); an image viewer counts down from the top.
  uint32_t x = s.firstNonFiniteX, y = imageHeight - 1 - s.firstNonFiniteY;
  std::string pixel = std::to_string(x) + "," + std::to_string(y);
  return warningIn(*o.fragmentShader, 0, 0,
                   plural(s.nonFiniteFragments, "fragment") +
                       " wrote a NaN or an infinite colour, which an 8-bit image stores as black or white (sqrt or "
                       "pow of a negative, normalize of a zero vector, a division by zero?); the first is at pixel (" +
                       std::to_string(x) + ", " + std::to_string(y) + ") of the image: see why with `" + debugCommand +
                       " --pixel " + pixel + "`");
}

}  // namespace

std::vector<fe::Diagnostic> pictureWarnings(const std::vector<DrawnObject>& draws, uint32_t imageHeight,
                                            const std::string& debugCommand) {
  std::vector<fe::Diagnostic> out;
  for (const DrawnObject& o : draws) {
    if (!o.vertexShader || !o.fragmentShader) continue;
    if (o.stats.primitivesAssembled > 0 && o.stats.trianglesRasterized == 0) out.push_back(nothingDrawnWarning(o));
    if (o.stats.nonFiniteFragments > 0) out.push_back(nonFiniteWarning(o, imageHeight, debugCommand));
  }
  return out;
}

}  // namespace pipette::pipeline
