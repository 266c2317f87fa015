// Texture images as piglit builds them. GL_RGBA textures are stored as llvmpipe stores them,
// 8 bits a channel, so values are rounded to n/255 here too; depth textures keep floats.
#include "pipeline/shader_test/piglit_textures.hpp"

#include "pipeline/assets/procedural_textures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace pipette::shader_test {

namespace {

using interp::ImageDim;
using pipeline::SamplerState;
using pipeline::Texture;
using pipeline::TextureFilter;
using pipeline::TextureLevel;
using pipeline::TextureWrap;

float unorm8(float v) { return std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f; }

TextureLevel solidLevel(int w, int h, int d) {
  TextureLevel l{w, h, d, std::vector<float>(size_t(w) * h * d * 4, 0.0f)};
  return l;
}

void store(TextureLevel& l, int x, int y, int z, const glm::vec4& c, bool quantize) {
  float* t = l.texels.data() + ((size_t(z) * l.height + y) * l.width + x) * 4;
  for (int i = 0; i < 4; ++i) t[i] = quantize ? unorm8(c[i]) : c[i];
}

SamplerState nearestClamped() {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  s.wrap = {TextureWrap::ClampToEdge, TextureWrap::ClampToEdge, TextureWrap::ClampToEdge};
  return s;
}

const glm::vec4 kRed(1, 0, 0, 1), kGreen(0, 1, 0, 1), kBlue(0, 0, 1, 1), kWhite(1, 1, 1, 1);

std::optional<int> toInt(const std::string& word) {
  char* end = nullptr;
  long v = std::strtol(word.c_str(), &end, 10);
  if (end == word.c_str() || *end) return std::nullopt;
  return static_cast<int>(v);
}

std::optional<std::vector<float>> numbers(const std::vector<std::string>& words, size_t from) {
  std::vector<float> out;
  for (size_t i = from; i < words.size(); ++i) {
    char* end = nullptr;
    float v = std::strtof(words[i].c_str(), &end);
    if (end == words[i].c_str() || *end) return std::nullopt;
    out.push_back(v);
  }
  return out;
}

std::unique_ptr<Texture> rgbwTexture(const std::vector<std::string>& w, int* unit, std::string* error) {
  if (w.size() >= 2 && (w[0] == "1D" || w[0] == "3D")) {
    auto u = toInt(w[1]);
    if (!u) return *error = "texture rgbw " + w[0] + " takes a unit", nullptr;
    *unit = *u;
    if (w[0] == "1D") {
      TextureLevel l = solidLevel(4, 1, 1);
      const glm::vec4 colours[4] = {kRed, kGreen, kBlue, kWhite};
      for (int x = 0; x < 4; ++x) store(l, x, 0, 0, colours[x], true);
      return std::make_unique<Texture>(ImageDim::Dim1D, false, std::vector<TextureLevel>{l}, nearestClamped());
    }
    TextureLevel l = solidLevel(2, 2, 2);
    const glm::vec4 colours[8] = {kRed, kGreen, kBlue, kWhite, {1, 1, 0, 1}, {1, 0, 1, 1}, {0, 1, 1, 1}, {0, 0, 0, 1}};
    for (int i = 0; i < 8; ++i) store(l, i & 1, (i >> 1) & 1, i >> 2, colours[i], true);
    return std::make_unique<Texture>(ImageDim::Dim3D, false, std::vector<TextureLevel>{l}, nearestClamped());
  }
  if (w.size() < 3) return *error = "texture rgbw takes UNIT (W, H)", nullptr;
  auto u = toInt(w[0]), width = toInt(w[1]), height = toInt(w[2]);
  if (!u || !width || !height || *width <= 0 || *height <= 0) return *error = "texture rgbw takes UNIT (W, H)", nullptr;
  *unit = *u;
  return std::make_unique<Texture>(ImageDim::Dim2D, false, std::vector<TextureLevel>{pipeline::makeRgbwImage(*width, *height)},
                                   nearestClamped());
}

// piglit_checkerboard_texture: w/2 x h/2 tiles, "black" at the bottom-left; border red.
std::unique_ptr<Texture> checkerboardTexture(const std::vector<std::string>& w, int* unit, std::string* error) {
  auto v = numbers(w, 0);
  if (!v || v->size() != 12) return *error = "texture checkerboard takes UNIT LEVEL (W, H) (black) (white)", nullptr;
  const std::vector<float>& n = *v;
  int level = int(n[1]), width = int(n[2]), height = int(n[3]);
  if (width <= 0 || height <= 0 || level < 0) return *error = "texture checkerboard: bad size or level", nullptr;
  *unit = int(n[0]);
  glm::vec4 black(n[4], n[5], n[6], n[7]), white(n[8], n[9], n[10], n[11]);
  TextureLevel l = pipeline::makeCheckerboardImage(width, height, width / 2, height / 2, black, white);
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  s.wrap = {TextureWrap::ClampToBorder, TextureWrap::ClampToBorder, TextureWrap::Repeat};
  s.borderColor = glm::vec4(1, 0, 0, 1);
  auto t = std::make_unique<Texture>(ImageDim::Dim2D, false, std::vector<TextureLevel>{}, s);
  t->setLevel(level, std::move(l));
  return t;
}

// piglit_miptree_texture: 8x8, levels 8 4 2 1 solid red, green, blue, white.
std::unique_ptr<Texture> miptreeTexture(const std::vector<std::string>& w, int* unit, std::string* error) {
  auto u = w.empty() ? std::nullopt : toInt(w[0]);
  if (!u) return *error = "texture miptree takes a unit", nullptr;
  *unit = *u;
  std::vector<TextureLevel> levels;
  const glm::vec4 colours[4] = {kRed, kGreen, kBlue, kWhite};
  for (int level = 0; level < 4; ++level) {
    int size = 8 >> level;
    TextureLevel l = solidLevel(size, size, 1);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) store(l, x, y, 0, colours[level], true);
    levels.push_back(std::move(l));
  }
  SamplerState s = nearestClamped();
  s.minFilter = TextureFilter::NearestMipmapNearest;
  return std::make_unique<Texture>(ImageDim::Dim2D, false, std::move(levels), s);
}

// piglit_depth_texture: depth x / (w - 1), left 0 to right 1; compare on, GL_GREATER.
std::unique_ptr<Texture> shadowTexture(bool oneD, const std::vector<std::string>& w, int* unit, std::string* error) {
  auto v = numbers(w, 0);
  if (!v || v->size() != (oneD ? 2u : 3u)) return *error = oneD ? "texture shadow1D takes UNIT (W)" : "texture shadow2D takes UNIT (W, H)", nullptr;
  *unit = int((*v)[0]);
  int width = int((*v)[1]), height = oneD ? 1 : int((*v)[2]);
  if (width <= 1 || height <= 0) return *error = "texture shadow: bad size", nullptr;
  TextureLevel l = solidLevel(width, height, 1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float d = float(x) / float(width - 1);
      store(l, x, y, 0, {d, d, d, 1.0f}, false);
    }
  SamplerState s = nearestClamped();
  s.compareEnable = true;
  s.compareFunc = pipeline::CompareFunc::Greater;
  auto t = std::make_unique<Texture>(oneD ? ImageDim::Dim1D : ImageDim::Dim2D, false, std::vector<TextureLevel>{l}, s);
  t->setDepthFormat(true);
  return t;
}

}  // namespace

void PiglitTextures::bind(int unit, Target target, std::unique_ptr<Texture> texture) {
  bound_[{unit, target}] = std::move(texture);
  activeUnit_ = unit;
}

std::optional<std::string> PiglitTextures::create(const TestCommand& c) {
  int unit = 0;
  std::string error;
  std::unique_ptr<Texture> t;
  if (c.mode == "rgbw") t = rgbwTexture(c.words, &unit, &error);
  else if (c.mode == "checkerboard") t = checkerboardTexture(c.words, &unit, &error);
  else if (c.mode == "miptree") t = miptreeTexture(c.words, &unit, &error);
  else if (c.mode == "shadow1D" || c.mode == "shadow2D") t = shadowTexture(c.mode == "shadow1D", c.words, &unit, &error);
  else return "texture " + c.mode + " is not a texture kind Pipette's shader-test runner makes";
  if (!t) return error;
  if (unit < 0 || unit >= 32) return "texture unit " + std::to_string(unit) + " is out of range";
  Target target{t->dim(), t->arrayed()};
  bind(unit, target, std::move(t));
  return std::nullopt;
}

const Texture* PiglitTextures::find(int unit, ImageDim dim, bool arrayed) const {
  auto it = bound_.find({unit, Target{dim, arrayed}});
  return it == bound_.end() ? nullptr : it->second.get();
}

}  // namespace pipette::shader_test

namespace pipette::shader_test {

namespace {

struct Named {
  const char* name;
  int value;
};

template <size_t N>
std::optional<int> lookup(const Named (&table)[N], const std::string& word) {
  for (const Named& n : table)
    if (word == n.name) return n.value;
  return std::nullopt;
}

constexpr Named kTargets[] = {{"1D", 0}, {"2D", 1}, {"3D", 2}, {"Rect", 3}, {"Cube", 4}, {"1DArray", 5}, {"2DArray", 6}};
constexpr Named kCompareFuncs[] = {{"never", 0}, {"less", 1}, {"equal", 2}, {"lequal", 3},
                                   {"greater", 4}, {"notequal", 5}, {"gequal", 6}, {"always", 7}};
constexpr Named kDepthModes[] = {{"luminance", 0}, {"intensity", 1}, {"alpha", 2}, {"red", 3}};
constexpr Named kFilters[] = {{"nearest", 0}, {"linear", 1}, {"nearest_mipmap_nearest", 2},
                              {"linear_mipmap_nearest", 3}, {"nearest_mipmap_linear", 4}, {"linear_mipmap_linear", 5}};
constexpr Named kWraps[] = {{"repeat", 0}, {"mirrored_repeat", 1}, {"clamp_to_edge", 2}, {"clamp_to_border", 3}};

std::pair<ImageDim, bool> targetOf(int t) {
  switch (t) {
    case 0: return {ImageDim::Dim1D, false};
    case 2: return {ImageDim::Dim3D, false};
    case 3: return {ImageDim::Rect, false};
    case 4: return {ImageDim::Cube, false};
    case 5: return {ImageDim::Dim1D, true};
    case 6: return {ImageDim::Dim2D, true};
    default: return {ImageDim::Dim2D, false};
  }
}

std::optional<std::string> applyParameter(SamplerState& s, const std::string& param, const std::string& value) {
  auto bad = [&]() { return std::optional<std::string>("bad " + param + " value '" + value + "'"); };
  if (param == "compare_func") {
    auto v = lookup(kCompareFuncs, value);
    if (!v) return bad();
    s.compareFunc = static_cast<pipeline::CompareFunc>(*v);
  } else if (param == "depth_mode") {
    auto v = lookup(kDepthModes, value);
    if (!v) return bad();
    s.depthMode = static_cast<pipeline::DepthTextureMode>(*v);
  } else if (param == "min" || param == "mag") {
    auto v = lookup(kFilters, value);
    if (!v || (param == "mag" && *v > 1)) return bad();
    (param == "min" ? s.minFilter : s.magFilter) = static_cast<TextureFilter>(*v);
  } else if (param == "wrap_s" || param == "wrap_t" || param == "wrap_r") {
    auto v = lookup(kWraps, value);
    if (!v) return bad();
    s.wrap[param == "wrap_s" ? 0 : param == "wrap_t" ? 1 : 2] = static_cast<TextureWrap>(*v);
  } else if (param == "lod_bias") {
    s.lodBias = std::strtof(value.c_str(), nullptr);
  } else if (param == "max_level" || param == "base_level") {
    (param == "max_level" ? s.maxLevel : s.baseLevel) = std::atoi(value.c_str());
  } else {
    return "unknown texture parameter '" + param + "'";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> PiglitTextures::setParameter(const TestCommand& c) {
  if (c.words.size() < 3) return "texparameter takes TARGET PARAMETER VALUE";
  auto target = lookup(kTargets, c.words[0]);
  if (!target) return "unknown texture target '" + c.words[0] + "'";
  auto [dim, arrayed] = targetOf(*target);
  auto it = bound_.find({activeUnit_, Target{dim, arrayed}});
  if (it == bound_.end()) return std::nullopt;  // GL: the default texture object; nothing samples it
  return applyParameter(it->second->sampler(), c.words[1], c.words[2]);
}

}  // namespace pipette::shader_test
