// Finding and checking #version: it must be the first directive; only the versions the GLSL
// and GLSL ES specifications define are accepted, with a profile that goes with them.
#include "frontend/version_directive.hpp"

#include <algorithm>
#include <charconv>

#include "frontend/glsl_tokens.hpp"

namespace pipette::frontend {

namespace {

constexpr int kDesktopVersions[] = {110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460};
constexpr int kEsVersions[] = {300, 310, 320};

bool contains(const int* begin, const int* end, int v) { return std::find(begin, end, v) != end; }

}  // namespace

VersionDirective findVersionDirective(const SourceText& source, std::string_view versionWhenAbsent) {
  VersionDirective v;
  std::vector<GlslToken> tokens = tokenizeGlsl(source.text());
  for (size_t i = 0; i + 1 < tokens.size(); ++i) {
    if (tokens[i].text != "#" || !tokens[i].firstOnLine) continue;
    if (tokens[i + 1].text != "version" || tokens[i + 1].line != tokens[i].line) continue;
    v.present = true;
    v.line = tokens[i].line;
    v.number = 0;
    if (i + 2 < tokens.size() && tokens[i + 2].line == v.line) {
      const GlslToken& n = tokens[i + 2];
      v.numberColumn = source.positionOf(n.offset).column;
      std::from_chars(n.text.data(), n.text.data() + n.text.size(), v.number);
      if (i + 3 < tokens.size() && tokens[i + 3].line == v.line) {
        v.profile = std::string(tokens[i + 3].text);
        v.profileColumn = source.positionOf(tokens[i + 3].offset).column;
      }
    }
    v.es = v.number == 100 || v.profile == "es";
    return v;
  }
  if (!versionWhenAbsent.empty()) {  // "300 es", "330 compatibility"
    std::vector<GlslToken> words = tokenizeGlsl(versionWhenAbsent);
    if (!words.empty()) std::from_chars(words[0].text.data(), words[0].text.data() + words[0].text.size(), v.number);
    if (words.size() > 1) v.profile = std::string(words[1].text);
    v.es = v.number == 100 || v.profile == "es";
    return v;
  }
  for (size_t i = 0; i + 2 < tokens.size(); ++i) {  // `precision mediump float;`
    bool statement = i == 0 || tokens[i - 1].text == ";" || tokens[i - 1].text == "}" || tokens[i].firstOnLine;
    std::string_view q = tokens[i + 1].text;
    if (statement && tokens[i].text == "precision" && (q == "lowp" || q == "mediump" || q == "highp")) {
      v.precisionImpliesEs = v.es = true;
      v.number = 100;
      break;
    }
  }
  return v;
}

bool isCoreProfile(const VersionDirective& v) {
  return !v.es && v.profile != "compatibility" && (v.profile == "core" || v.number >= 150);
}

std::string dialectName(const VersionDirective& v) {
  int n = v.number;
  std::string number = std::to_string(n / 100) + "." + (n % 100 < 10 ? "0" : "") + std::to_string(n % 100);
  if (v.es) return "GLSL ES " + number;
  if (v.profile == "compatibility") return "GLSL " + number + " compatibility";
  return "GLSL " + number + (isCoreProfile(v) ? " core" : "");
}

std::optional<Diagnostic> checkVersionDirective(const VersionDirective& v, const SourceText& source,
                                                const std::string& path) {
  if (!v.present) return std::nullopt;
  Diagnostic d;
  d.file = path;
  d.line = v.line;
  d.column = v.numberColumn;
  d.sourceLineText = std::string(source.line(v.line));
  bool desktop = contains(std::begin(kDesktopVersions), std::end(kDesktopVersions), v.number);
  bool es = contains(std::begin(kEsVersions), std::end(kEsVersions), v.number);
  if (v.number == 0) {
    d.message = "#version needs a number, e.g. '#version 330 core'";
  } else if (!desktop && !es && v.number != 100) {
    d.message = "'#version " + std::to_string(v.number) +
                "' is not a GLSL version; use 110, 120, 130, 140, 150, 330, 400-460, "
                "or 100, 300 es, 310 es, 320 es";
  } else if (es && v.profile != "es") {
    d.message = "GLSL ES versions need the 'es' profile: '#version " + std::to_string(v.number) + " es'";
  } else if (!v.profile.empty() && v.profile != "core" && v.profile != "compatibility" && v.profile != "es") {
    d.column = v.profileColumn;
    d.message = "unknown profile '" + v.profile + "' (expected core, compatibility or es)";
  } else if ((v.number == 100 || desktop) && v.profile == "es") {
    d.column = v.profileColumn;
    d.message = v.number == 100 ? "write '#version 100' without 'es' (GLSL ES 1.00 has no profile)"
                                : "'es' goes with 300, 310 or 320, not " + std::to_string(v.number);
  } else if (!v.profile.empty() && v.number < 150 && v.profile != "es") {
    d.column = v.profileColumn;
    d.message = "profiles start at '#version 150'; '" + v.profile + "' is not allowed with " +
                std::to_string(v.number);
  } else {
    return std::nullopt;
  }
  return d;
}

}  // namespace pipette::frontend
