// Fragment stage: varyings into quad lanes, built-ins, one interpreter run per kQuadsPerBatch
// quads (eight with 32-lane batches).
#include "pipeline/fragment_stage.hpp"

#include <bit>
#include <cstring>
#include <spirv/unified1/spirv.hpp>

namespace pipette::pipeline {

namespace {

using interp::kLanes;

InterpolationMode modeOf(interp::Interpolation i) {
  switch (i) {
    case interp::Interpolation::Flat: return InterpolationMode::Flat;
    case interp::Interpolation::NoPerspective: return InterpolationMode::NoPerspective;
    default: return InterpolationMode::Smooth;
  }
}

InterpolationMode modeOf(frontend::Interpolation i) {
  switch (i) {
    case frontend::Interpolation::Flat: return InterpolationMode::Flat;
    case frontend::Interpolation::NoPerspective: return InterpolationMode::NoPerspective;
    default: return InterpolationMode::Smooth;
  }
}

// The legacy colours follow glShadeModel(GL_FLAT); user varyings follow their qualifiers.
bool followsShadeModel(const std::string& name) {
  return name == "pipette_Color" || name == "pipette_SecondaryColor";
}

// The interface-block member whose fragment locations hold `location` (a block is one
// variable to the interpreter, its members consecutive slots).
const frontend::VaryingLink* blockMemberAt(const frontend::LinkResult& link, int32_t location) {
  for (const frontend::VaryingLink& l : link.varyings)
    if (l.blockMember && location >= l.fragmentLocation && location < l.fragmentLocation + l.locationCount) return &l;
  return nullptr;
}

}  // namespace

FragmentStage::FragmentStage(std::shared_ptr<const interp::Module> module, const VertexOutputLayout& vertexLayout,
                             const frontend::LinkResult& link, const RasterState& raster)
    : module_(module), batch_(module) {
  for (const interp::InterfaceVariable& v : module_->inputs) {
    if (v.builtIn == spv::BuiltInFragCoord) fragCoord_ = &v;
    else if (v.builtIn == spv::BuiltInFrontFacing) frontFacing_ = &v;
    else if (v.builtIn == spv::BuiltInPointCoord) pointCoord_ = &v;
  }
  for (const interp::InterfaceVariable& v : module_->outputs) {
    if (v.builtIn == spv::BuiltInFragDepth) fragDepth_ = &v;
    if (v.builtIn >= 0) continue;
    for (const interp::InterfaceVariable::Slot& s : v.slots) {
      if (s.location < 0 || s.location >= int32_t(kMaxColorTargets)) continue;
      if (colorSlots_.size() <= size_t(s.location)) colorSlots_.resize(s.location + 1);
      colorSlots_[s.location] = {&v, s.firstWord, s.words};
    }
  }
  rebind(vertexLayout, link, raster);
}

void FragmentStage::rebind(const VertexOutputLayout& vertexLayout, const frontend::LinkResult& link,
                           const RasterState& raster) {
  twoSided_ = raster.twoSidedColor;
  varyings_.clear();  // keeps its capacity: a draw allocates nothing here
  coefficientsOf_ = nullptr;
  bindVaryings(vertexLayout, link, raster);
}

void FragmentStage::bindVaryings(const VertexOutputLayout& layout, const frontend::LinkResult& link,
                                 const RasterState& raster) {
  auto recordOffset = [&](int32_t baseVertexLocation, int32_t delta) -> int32_t {
    if (baseVertexLocation < 0) return -1;
    const VaryingSlot* slot = layout.findLocation(baseVertexLocation + delta);
    return slot ? int32_t(slot->offset) : -1;
  };
  for (const interp::InterfaceVariable& v : module_->inputs) {
    if (v.builtIn == spv::BuiltInClipDistance && layout.clip.clipDistanceCount) {
      // gl_ClipDistance read in the fragment shader: the vertex values, interpolated.
      varyings_.push_back({v.memoryOffset, std::min(v.words, layout.clip.clipDistanceCount), 4,
                           -1, InterpolationMode::Smooth});
      continue;
    }
    if (v.builtIn >= 0) continue;
    const frontend::VaryingLink* found = nullptr;
    for (const frontend::VaryingLink& l : link.varyings)
      if (l.fragmentInput == v.name) found = &l;
    for (const interp::InterfaceVariable::Slot& s : v.slots) {
      const frontend::VaryingLink* member = found ? nullptr : blockMemberAt(link, s.location);
      if (member) found = member;
      Varying var;
      var.memoryOffset = v.memoryOffset + s.firstWord * uint32_t(kLanes);
      var.words = s.words;
      // An interpolation qualifier on a redeclared gl_Color (or on the vertex shader's
      // gl_FrontColor/gl_BackColor) takes precedence over the shade model (GL 3.0
      // compatibility, 2.19.1). SPIR-V has no `smooth` decoration: the linker says whether
      // one was written.
      const bool qualified = v.interpolation != interp::Interpolation::Smooth || (found && found->explicitInterpolation);
      var.mode = (raster.flatShade && followsShadeModel(v.name) && !qualified) ? InterpolationMode::Flat
                                                                                : modeOf(v.interpolation);
      if (member) var.mode = modeOf(member->memberInterpolation);
      if (found) {
        int32_t delta = s.location - found->fragmentLocation;
        var.front = recordOffset(found->vertexLocation, delta);
        var.back = recordOffset(found->backVertexLocation, delta);
      }
      varyings_.push_back(var);
      if (member) found = nullptr;
    }
  }
  size_t components = 0;
  for (const Varying& v : varyings_) components += v.words;
  coefficients_.resize(3 * components);  // keeps its capacity: a draw allocates nothing here
  constant_.resize(varyings_.size());
}

void FragmentStage::computeCoefficients(const SetupTriangle& t, const float* records, uint32_t stride) {
  coefficientsOf_ = &t;
  const bool back = !t.frontFacing && twoSided_;
  float* k = coefficients_.data();  // sized by bindVaryings: 3 floats per varying component
  for (size_t i = 0; i < varyings_.size(); ++i) {
    const Varying& v = varyings_[i];
    const int32_t offset = (back && v.back >= 0) ? v.back : v.front;
    constant_[i] = offset < 0 || v.mode == InterpolationMode::Flat;
    for (uint32_t c = 0; c < v.words; ++c, k += 3) {
      if (offset < 0) {  // nothing feeds it: zeros (the linker reports real mismatches)
        k[0] = k[1] = k[2] = 0.0f;
      } else if (v.mode == InterpolationMode::Flat) {
        k[0] = records[size_t(t.provokingVertex) * stride + offset + c];
        k[1] = k[2] = 0.0f;
      } else {
        // a = w0 a0 + w1 a1 + w2 a2 with perspective-correct (smooth) or screen-linear weights,
        // evaluated as a0 + w1 (a1 - a0) + w2 (a2 - a0) (w0 = 1 - w1 - w2) so that a varying
        // equal at all three vertices is exactly that value, as in llvmpipe (piglit compares
        // with ==).
        const float a0 = records[size_t(t.vertex[0]) * stride + offset + c];
        const float a1 = records[size_t(t.vertex[1]) * stride + offset + c];
        const float a2 = records[size_t(t.vertex[2]) * stride + offset + c];
        k[0] = a0, k[1] = a1 - a0, k[2] = a2 - a0;
      }
    }
  }
}

void FragmentStage::load(const QuadBatch& b, const float* records, uint32_t stride) {
  // Quads come triangle by triangle, so the slots of one triangle are consecutive: each such
  // run is loaded with wide vectors, and a quad vector for a last quad that does not fill one.
  constexpr uint32_t kWide = laneCount<f32xWide>;
  for (uint32_t first = 0; first < b.slots;) {
    const SetupTriangle& t = *b.quad[first]->triangle;
    uint32_t end = first + 1;
    while (end < b.slots && b.quad[end]->triangle == &t) ++end;
    if (&t != coefficientsOf_) computeCoefficients(t, records, stride);
    const uint32_t base = first * kQuadLanes, lanes = (end - first) * kQuadLanes;
    if (lanes >= kWide) loadLanes<f32xWide>(b, base, lanes / kWide, t);
    if (lanes % kWide) loadLanes<f32x4>(b, base + lanes / kWide * kWide, 1, t);
    first = end;
  }
}

// `chunks` vectors V of lanes from `base` on, all of triangle t: barycentricsAt
// (interpolation.hpp) per chunk, then the varyings, with what depends only on the triangle
// read once for all the chunks.
template <class V>
void FragmentStage::loadLanes(const QuadBatch& b, uint32_t base, uint32_t chunks, const SetupTriangle& t) {
  constexpr uint32_t kWidth = laneCount<V>, kMaxChunks = uint32_t(kLanes) / kWidth;
  Barycentrics<V> bary[kMaxChunks];
  for (uint32_t c = 0; c < chunks; ++c) {
    const uint32_t lane = base + c * kWidth;
    bary[c] = barycentricsAt(t, loadAs<V>(b.x.data() + lane) - splatAs<V>(t.refX),
                             loadAs<V>(b.y.data() + lane) - splatAs<V>(t.refY));
  }
  const float* k = coefficients_.data();
  for (size_t i = 0; i < varyings_.size(); ++i) {
    const Varying& v = varyings_[i];
    uint32_t* dst = batch_.words(v.memoryOffset) + base;  // component comp at dst[comp * kLanes]
    if (constant_[i]) {
      for (uint32_t comp = 0; comp < v.words; ++comp, k += 3)
        for (uint32_t c = 0; c < chunks; ++c) storeAs(dst + comp * kLanes + c * kWidth, splatAs<V>(k[0]));
      continue;
    }
    const bool smooth = v.mode == InterpolationMode::Smooth;
    for (uint32_t comp = 0; comp < v.words; ++comp, k += 3) {
      const V k0 = splatAs<V>(k[0]), k1 = splatAs<V>(k[1]), k2 = splatAs<V>(k[2]);
      for (uint32_t c = 0; c < chunks; ++c) {
        const std::array<V, 3>& w = smooth ? bary[c].perspective : bary[c].linear;
        storeAs(dst + comp * kLanes + c * kWidth, k0 + w[1] * k1 + w[2] * k2);
      }
    }
  }
  const uint32_t lanes = chunks * kWidth;
  if (fragCoord_) {  // GL window coordinates: pixel centres, y up from the bottom row
    uint32_t* dst = batch_.words(fragCoord_->memoryOffset) + base;
    std::memcpy(dst + 0 * kLanes, b.x.data() + base, lanes * sizeof(float));
    std::memcpy(dst + 1 * kLanes, b.y.data() + base, lanes * sizeof(float));
    std::memcpy(dst + 2 * kLanes, b.z.data() + base, lanes * sizeof(float));
    for (uint32_t c = 0; c < chunks; ++c) storeAs(dst + 3 * kLanes + c * kWidth, bary[c].oneOverW);
  }
  if (frontFacing_) {
    uint32_t* dst = batch_.words(frontFacing_->memoryOffset) + base;
    for (uint32_t l = 0; l < lanes; ++l) dst[l] = t.frontFacing ? 1u : 0u;
  }
  if (pointCoord_) {
    uint32_t* dst = batch_.words(pointCoord_->memoryOffset) + base;
    for (uint32_t l = 0; l < lanes; ++l) {
      std::array<float, 2> pc = pointCoord(t, b.x[base + l], b.y[base + l]);
      dst[l] = std::bit_cast<uint32_t>(pc[0]);
      dst[kLanes + l] = std::bit_cast<uint32_t>(pc[1]);
    }
  }
}

interp::RunResult FragmentStage::run(const QuadBatch& b) {
  interp::LaneMask lanes = 0, helpers = 0;
  for (uint32_t s = 0; s < b.slots; ++s) {
    lanes |= 0xFu << (s * kQuadLanes);
    helpers |= (~uint32_t(b.coverage[s]) & 0xFu) << (s * kQuadLanes);
  }
  batch_.setHelperLanes(helpers);
  return batch_.run(lanes);
}

glm::vec4 FragmentStage::convertColor(const ColorSlot& slot, uint32_t lane) const {
  const uint32_t* words = batch_.words(slot.variable->memoryOffset + slot.firstWord * uint32_t(kLanes));
  glm::vec4 out(0.0f, 0.0f, 0.0f, 1.0f);
  for (uint32_t c = 0; c < slot.words && c < 4; ++c) {
    uint32_t w = words[c * kLanes + lane];
    switch (slot.variable->scalar) {  // integer outputs into a float/unorm target: as values
      case interp::ScalarKind::Int: out[c] = float(int32_t(w)); break;
      case interp::ScalarKind::UInt: case interp::ScalarKind::Bool: out[c] = float(w); break;
      default: std::memcpy(&out[c], &w, 4);
    }
  }
  return out;
}

float FragmentStage::depth(uint32_t lane) const {
  return std::bit_cast<float>(batch_.words(fragDepth_->memoryOffset)[lane]);
}

}  // namespace pipette::pipeline
