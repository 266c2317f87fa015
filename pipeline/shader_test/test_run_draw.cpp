// TestRun's draws: [vertex data] columns as attribute streams, the current values of
// fixed-function attributes with no array (gl_Color from `color`), samplers bound to the
// texture units `uniform int` chose (and the depth mode of shadow samplers' textures), and the
// DrawCall itself.
#include <algorithm>

#include "frontend/shadow_depth_mode.hpp"
#include "pipeline/shader_test/test_run.hpp"

namespace pipette::shader_test {

namespace {

using pipeline::AttributeStream;
using pipeline::PrimitiveTopology;

struct ModeName {
  const char* name;
  PrimitiveTopology topology;
  bool loop;
};

// GL_QUAD_STRIP fills as a triangle strip and GL_POLYGON (convex) as a fan; GL_LINE_LOOP is
// a line strip closed by an index list.
constexpr ModeName kModes[] = {
    {"GL_POINTS", PrimitiveTopology::Points, false},
    {"GL_LINES", PrimitiveTopology::Lines, false},
    {"GL_LINE_STRIP", PrimitiveTopology::LineStrip, false},
    {"GL_LINE_LOOP", PrimitiveTopology::LineStrip, true},
    {"GL_TRIANGLES", PrimitiveTopology::Triangles, false},
    {"GL_TRIANGLE_STRIP", PrimitiveTopology::TriangleStrip, false},
    {"GL_TRIANGLE_FAN", PrimitiveTopology::TriangleFan, false},
    {"GL_QUADS", PrimitiveTopology::Quads, false},
    {"GL_QUAD_STRIP", PrimitiveTopology::TriangleStrip, false},
    {"GL_POLYGON", PrimitiveTopology::TriangleFan, false},
};

interp::ImageDim imageDimOf(frontend::SamplerDim d) {
  switch (d) {
    case frontend::SamplerDim::Dim1D: return interp::ImageDim::Dim1D;
    case frontend::SamplerDim::Dim3D: return interp::ImageDim::Dim3D;
    case frontend::SamplerDim::Cube: return interp::ImageDim::Cube;
    case frontend::SamplerDim::Rect: return interp::ImageDim::Rect;
    case frontend::SamplerDim::Buffer: return interp::ImageDim::Buffer;
    default: return interp::ImageDim::Dim2D;
  }
}

// One [vertex data] column as a stream named after the attribute (gl_ names lowered).
AttributeStream columnStream(const VertexData& data, size_t column, uint32_t offset) {
  const VertexColumn& col = data.columns[column];
  AttributeStream s;
  s.name = col.name.starts_with("gl_") ? "pipette_" + col.name.substr(3) : col.name;
  s.components = uint32_t(std::clamp(col.components, 1, 4));
  s.integer = col.type == "int" || col.type == "uint";
  for (const std::vector<double>& row : data.rows)
    for (uint32_t c = 0; c < s.components; ++c) {
      double v = offset + c < row.size() ? row[offset + c] : 0.0;
      if (!s.integer) s.floats.push_back(float(v));
      else if (col.type == "uint") s.ints.push_back(int32_t(uint32_t(int64_t(v))));
      else s.ints.push_back(int32_t(int64_t(v)));
    }
  return s;
}

frontend::DepthModeCode depthModeCode(pipeline::DepthTextureMode mode) {
  switch (mode) {
    case pipeline::DepthTextureMode::Luminance: return frontend::DepthModeCode::Luminance;
    case pipeline::DepthTextureMode::Intensity: return frontend::DepthModeCode::Intensity;
    case pipeline::DepthTextureMode::Alpha: return frontend::DepthModeCode::Alpha;
    case pipeline::DepthTextureMode::Red: return frontend::DepthModeCode::Red;
  }
  return frontend::DepthModeCode::Luminance;
}

}  // namespace

TestRun::Outcome TestRun::drawArrays(const TestCommand& c) {
  if (Outcome o = requireProgram()) return stopped_ = true, o;
  const ModeName* mode = nullptr;
  for (const ModeName& m : kModes)
    if (c.mode == m.name) mode = &m;
  if (!mode) return stopped_ = true, "unknown drawing mode \"" + c.mode + "\"";
  // glDrawArraysInstanced: every instance runs the vertex shader with its gl_InstanceID.
  const int64_t instances = c.instanced ? int64_t(c.numbers[2]) : 1;
  if (instances < 0) return stopped_ = true, "draw arrays instanced: the instance count " + std::to_string(instances) + " is negative";
  if (instances == 0) return std::nullopt;  // GL draws nothing
  // Without [vertex data] no array is enabled: the shader works from gl_VertexID.
  static const VertexData kNoData;
  const VertexData& data = file_.vertexData ? *file_.vertexData : kNoData;
  const int64_t first = int64_t(c.numbers[0]), count = int64_t(c.numbers[1]);
  if (first < 0 || count <= 0 || (file_.vertexData && size_t(first + count) > data.rows.size()))
    return stopped_ = true, "draw arrays " + std::to_string(first) + " " + std::to_string(count) + " is outside the " +
                                std::to_string(data.rows.size()) + " rows of [vertex data]";
  std::vector<AttributeStream> streams;
  uint32_t offset = 0;
  for (size_t i = 0; i < data.columns.size(); ++i) {
    streams.push_back(columnStream(data, i, offset));
    offset += uint32_t(std::max(1, data.columns[i].components));
  }
  std::vector<uint32_t> indices;
  if (mode->loop) {
    for (int64_t i = 0; i < count; ++i) indices.push_back(uint32_t(first + i));
    indices.push_back(uint32_t(first));
  }
  return draw(mode->topology, std::move(streams), uint32_t(first), uint32_t(count), std::move(indices), uint32_t(instances));
}

// Attributes with no array read their current value (glColor, glNormal, ...).
void TestRun::addConstantAttributes(std::vector<AttributeStream>& streams, uint32_t vertexCount) const {
  struct Current {
    const char* name;
    glm::vec4 value;
    uint32_t components;
  };
  const Current currents[] = {
      {"pipette_Color", legacy_.color, 4},
      {"pipette_SecondaryColor", legacy_.secondaryColor, 4},
      {"pipette_Normal", glm::vec4(legacy_.normal, 0.0f), 3},
  };
  for (const Current& cur : currents) {
    if (!vertexInput(cur.name)) continue;
    bool given = std::any_of(streams.begin(), streams.end(), [&](const AttributeStream& s) { return s.name == cur.name; });
    if (given) continue;
    AttributeStream s;
    s.name = cur.name;
    s.components = cur.components;
    for (uint32_t v = 0; v < vertexCount; ++v)
      for (uint32_t k = 0; k < cur.components; ++k) s.floats.push_back(cur.value[int(k)]);
    streams.push_back(std::move(s));
  }
}

const pipeline::Texture* TestRun::samplerTexture(const frontend::SamplerBinding& s, int element) const {
  std::string name = s.arraySize ? s.displayName + "[" + std::to_string(element) + "]" : s.displayName;
  int unit = uniforms_->samplerUnit(name);
  if (s.arraySize && element == 0 && unit == 0) unit = uniforms_->samplerUnit(s.displayName);
  return textures_.find(unit, imageDimOf(s.dimension), s.arrayed);
}

std::vector<pipeline::ImageBinding> TestRun::imageBindings(int stage) const {
  const frontend::Reflection& r = stage == 0 ? program_->vertexShader.reflection : program_->fragmentShader.reflection;
  std::vector<pipeline::ImageBinding> out;
  for (const frontend::SamplerBinding& s : r.samplers)
    for (int i = 0; i < std::max(1, s.arraySize); ++i)
      if (const pipeline::Texture* t = samplerTexture(s, i)) out.push_back({uint32_t(s.set), uint32_t(s.binding), uint32_t(i), t});
  return out;
}

// The GL_DEPTH_TEXTURE_MODE of the texture each shadow sampler reads goes into the hidden
// uniform the frontend declared for it, where its shadow1D/shadow2D lowering reads it
// (frontend/shadow_depth_mode.hpp); an unbound sampler reads luminance, GL's default.
void TestRun::feedDepthModes(int stage) {
  const frontend::Reflection& r = stage == 0 ? program_->vertexShader.reflection : program_->fragmentShader.reflection;
  frontend::UniformData& block = uniforms_->block(stage);
  for (const frontend::SamplerBinding& s : r.samplers) {
    if (!s.shadow) continue;
    const std::string uniform = frontend::depthModeUniformName(s.displayName);
    for (int i = 0; i < std::max(1, s.arraySize); ++i) {
      std::string name = s.arraySize ? uniform + "[" + std::to_string(i) + "]" : uniform;
      if (!block.has(name)) continue;
      const pipeline::Texture* t = samplerTexture(s, i);
      int32_t code = int32_t(depthModeCode(t ? t->sampler().depthMode : pipeline::DepthTextureMode::Luminance));
      block.set(name, std::span<const int32_t>(&code, 1));
    }
  }
}

TestRun::Outcome TestRun::draw(PrimitiveTopology topology, std::vector<AttributeStream> streams, uint32_t first,
                               uint32_t count, std::vector<uint32_t> indices, uint32_t instances) {
  uint32_t vertices = first + count;
  for (uint32_t i : indices) vertices = std::max(vertices, i + 1);
  addConstantAttributes(streams, vertices);
  pipeline::DrawCall call;
  call.program = &*program_;
  call.attributes = std::move(streams);
  call.indices = std::move(indices);
  call.firstVertex = call.indices.empty() ? first : 0;
  call.vertexCount = call.indices.empty() ? count : uint32_t(call.indices.size());
  call.instanceCount = instances;
  call.state.topology = topology;
  call.state.raster.cullMode = cull_;
  call.state.raster.clipDistancesEnabled = legacy_.clipPlanesEnabled();
  call.state.raster.twoSidedColor = legacy_.twoSidedColor;
  call.state.raster.flatShade = legacy_.flatShade;
  call.state.raster.programPointSize = programPointSize_;
  call.state.viewport = {0.0f, 0.0f, float(framebuffer_->width()), float(framebuffer_->height())};
  call.state.depth.testEnable = depthTest_;
  call.state.depth.func = depthFunc_;
  call.state.raster.provokingVertex = provokingFirst_ ? pipeline::ProvokingVertex::First : pipeline::ProvokingVertex::Last;
  call.clipPlanes = legacy_.eyeClipPlanes();
  for (int stage = 0; stage < 2; ++stage) {
    legacy_.writeUniforms(uniforms_->block(stage));
    feedDepthModes(stage);
  }
  call.vertexUniforms = uniforms_->bindings(0);
  call.fragmentUniforms = uniforms_->bindings(1);
  call.vertexImages = imageBindings(0);
  call.fragmentImages = imageBindings(1);
  pipeline::DrawResult r = renderer_.draw(call, *framebuffer_);
  if (r.ok) return std::nullopt;
  result_.status = TestStatus::Error;
  stopped_ = true;
  return r.error;
}

void TestRun::finish() {
  if (!program_ && !linkErrorExpected_ && result_.status == TestStatus::Pass) {
    result_.status = TestStatus::Error;
    result_.message = linkError_;
  }
  if (result_.message.empty() && !result_.failures.empty() && result_.status != TestStatus::Pass)
    result_.message = result_.failures.front() +
                      (result_.failures.size() > 1 ? " (and " + std::to_string(result_.failures.size() - 1) + " more)" : "");
  if (options_.keepFramebuffer) result_.framebuffer = framebuffer_;
  if (options_.keepProgram && program_) result_.program = std::make_shared<const pipeline::ShaderProgram>(*program_);
}

}  // namespace pipette::shader_test
