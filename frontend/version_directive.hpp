// The shader's `#version` line as written, checked against the GLSL versions that exist, so
// `#version 999` gets a line and column (glslang says only "version not supported"), and the
// dialect a file without one is written in.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "frontend/diagnostic.hpp"
#include "frontend/source_text.hpp"

namespace pipette::frontend {

struct VersionDirective {
  bool present = false;  // no #version means GLSL 1.10, or GLSL ES 1.00 (see precisionImpliesEs)
  int number = 110;
  bool es = false;       // `#version 100` and `#version 3x0 es`
  // No #version, but a `precision` statement: WebGL 1 code, which is GLSL ES 1.00 (number 100,
  // es). Desktop GLSL has no precision statement before 1.30, so no desktop driver takes it.
  bool precisionImpliesEs = false;
  std::string profile;   // "core", "compatibility", "es" or empty, as written
  int line = 0;
  int numberColumn = 0;
  int profileColumn = 0;
};

// The directive as written; without one, `versionWhenAbsent` ("300 es") when given, else 1.10 or
// (precisionImpliesEs) ES 1.00. `present` stays false either way.
VersionDirective findVersionDirective(const SourceText& source, std::string_view versionWhenAbsent = {});

// The core profile: `core`, or 1.50 and later without a profile (GLSL 1.50 section 3.3).
bool isCoreProfile(const VersionDirective& version);

// "GLSL 1.10", "GLSL 3.30 core", "GLSL 1.50 compatibility", "GLSL ES 1.00".
std::string dialectName(const VersionDirective& version);

// An error diagnostic (with path, line, column and the line's text) when the directive names
// a version or profile that GLSL does not have; nullopt when it is fine.
std::optional<Diagnostic> checkVersionDirective(const VersionDirective& version,
                                                const SourceText& source, const std::string& path);

}  // namespace pipette::frontend
