// Printing GLSL values as GLSL source writes them, and as JSON.
#include "interpreter/debug/glsl_value.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace pipette::interp::debug {

namespace {

// The shortest decimal that reads back as the same float ("0.1", not 0.100000001490116).
std::string shortestFloat(float f) {
  char text[32];
  auto r = std::to_chars(text, text + sizeof text, f);
  return std::string(text, r.ptr);
}

}  // namespace

std::string formatScalar(ScalarKind scalar, uint32_t word) {
  switch (scalar) {
    case ScalarKind::Bool: return word ? "true" : "false";
    case ScalarKind::Int: return std::to_string(std::bit_cast<int32_t>(word));
    case ScalarKind::UInt: return std::to_string(word) + "u";
    default: break;
  }
  const float f = std::bit_cast<float>(word);
  if (std::isnan(f)) return "nan";
  if (std::isinf(f)) return f < 0 ? "-inf" : "inf";
  std::string s = shortestFloat(f);
  // A GLSL float literal has a point or an exponent: 1 is an int, 1.0 a float.
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string formatValue(const GlslType& type, std::span<const uint32_t> words, uint32_t maxElements) {
  if (words.size() < type.words) return "<" + type.name + ": missing words>";
  switch (type.kind) {
    case GlslType::Kind::Scalar:
      return formatScalar(type.scalar, words[0]);
    case GlslType::Kind::Opaque:
      return type.name + "(slot " + std::to_string(words[0]) + ")";
    case GlslType::Kind::Void:
      return "void";
    default:
      break;
  }
  std::string out = type.name + "(";
  std::vector<ValuePart> parts = partsOf(type);
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i) out += ", ";
    if (maxElements && type.kind == GlslType::Kind::Array && i == maxElements) {
      out += "...";
      break;
    }
    if (type.kind == GlslType::Kind::Struct) out += parts[i].name + ": ";
    out += formatValue(*parts[i].type, words.subspan(parts[i].offset), maxElements);
  }
  return out + ")";
}

nlohmann::json toJson(const GlslType& type, std::span<const uint32_t> words) {
  if (words.size() < type.words) return nullptr;
  switch (type.kind) {
    case GlslType::Kind::Scalar:
      switch (type.scalar) {
        case ScalarKind::Bool: return words[0] != 0;
        case ScalarKind::Int: return std::bit_cast<int32_t>(words[0]);
        case ScalarKind::UInt: return words[0];
        default: {
          const float f = std::bit_cast<float>(words[0]);
          if (std::isnan(f)) return "NaN";
          if (std::isinf(f)) return f < 0 ? "-Infinity" : "Infinity";
          return std::strtod(shortestFloat(f).c_str(), nullptr);
        }
      }
    case GlslType::Kind::Opaque:
      return words[0];
    case GlslType::Kind::Struct: {
      nlohmann::json object = nlohmann::json::object();
      for (const ValuePart& p : partsOf(type)) object[p.name] = toJson(*p.type, words.subspan(p.offset));
      return object;
    }
    case GlslType::Kind::Void:
      return nullptr;
    default: {
      nlohmann::json array = nlohmann::json::array();
      for (const ValuePart& p : partsOf(type)) array.push_back(toJson(*p.type, words.subspan(p.offset)));
      return array;
    }
  }
}

std::vector<ValuePart> partsOf(const GlslType& type) {
  static const char* const kComponents[] = {"x", "y", "z", "w"};
  std::vector<ValuePart> parts;
  switch (type.kind) {
    case GlslType::Kind::Vector:
      for (uint32_t i = 0; i < type.count; ++i)
        parts.push_back({i < 4 ? kComponents[i] : "[" + std::to_string(i) + "]", &type.element(), i});
      break;
    case GlslType::Kind::Matrix: case GlslType::Kind::Array:
      for (uint32_t i = 0; i < type.count; ++i)
        parts.push_back({"[" + std::to_string(i) + "]", &type.element(), i * type.element().words});
      break;
    case GlslType::Kind::Struct:
      for (uint32_t i = 0; i < type.members.size(); ++i)
        parts.push_back({type.memberNames[i], &type.members[i], type.memberOffsets[i]});
      break;
    default:
      break;
  }
  return parts;
}

bool hasNanOrInf(const GlslType& type, std::span<const uint32_t> words) {
  if (words.size() < type.words) return false;
  if (type.kind == GlslType::Kind::Scalar)
    return type.scalar == ScalarKind::Float && !std::isfinite(std::bit_cast<float>(words[0]));
  if (type.isNumeric()) {
    if (type.scalar != ScalarKind::Float) return false;
    for (uint32_t i = 0; i < type.words; ++i)
      if (!std::isfinite(std::bit_cast<float>(words[i]))) return true;
    return false;
  }
  for (const ValuePart& p : partsOf(type))
    if (hasNanOrInf(*p.type, words.subspan(p.offset))) return true;
  return false;
}

}  // namespace pipette::interp::debug
