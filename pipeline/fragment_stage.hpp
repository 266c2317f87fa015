// The fragment stage: loads up to kQuadsPerBatch 2x2 quads into one interpreter batch
// (varyings interpolated at every lane, covered or not, so helper lanes give correct
// derivatives; gl_FragCoord, gl_FrontFacing, gl_PointCoord), runs the fragment shader, and
// hands back colours, depth and discards per lane.
#pragma once
#include <array>
#include <bit>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "frontend/stage_linker.hpp"
#include "interpreter/batch.hpp"
#include "pipeline/interpolation.hpp"
#include "pipeline/rasterizer.hpp"
#include "pipeline/state.hpp"
#include "pipeline/vertex_stage.hpp"

namespace pipette::pipeline {

// The quads of one interpreter batch, as the renderer collects them: slot s holds a quad's
// lanes 4s .. 4s+3. Per slot the quad (position and triangle) and the lanes to shade; per lane
// the pixel centre in window coordinates and the window z, which the early depth test
// needed first.
struct QuadBatch {
  uint32_t slots = 0;
  std::array<const Quad*, interp::kQuadsPerBatch> quad{};
  std::array<uint8_t, interp::kQuadsPerBatch> coverage{};
  alignas(64) std::array<float, interp::kLanes> x{}, y{}, z{};

  void add(const Quad& q, uint32_t mask, const QuadCentres& centres, f32x4 depth) {
    quad[slots] = &q;
    coverage[slots] = uint8_t(mask);
    storeF32x4(x.data() + slots * kQuadLanes, centres.x);
    storeF32x4(y.data() + slots * kQuadLanes, centres.y);
    storeF32x4(z.data() + slots * kQuadLanes, depth);
    ++slots;
  }
  f32x4 depth(uint32_t slot) const { return loadF32x4(z.data() + slot * kQuadLanes); }
};

// Aligned to cache lines, like the state it owns: each worker thread writes its own stage all
// the time (see interp::CacheLineVector).
class alignas(interp::kCacheLine) FragmentStage {
 public:
  FragmentStage(std::shared_ptr<const interp::Module> module, const VertexOutputLayout& vertexLayout,
                const frontend::LinkResult& link, const RasterState& raster);

  interp::Batch& batch() { return batch_; }
  // For the next draw with the same shader: the varyings fed from `vertexLayout` and the
  // raster state's shade model and two-sided colour, as the constructor sets them.
  void rebind(const VertexOutputLayout& vertexLayout, const frontend::LinkResult& link, const RasterState& raster);
  const interp::Module& module() const { return *module_; }
  const std::shared_ptr<const interp::Module>& modulePointer() const { return module_; }

  // Loads every slot of `b` into the batch: varyings and built-ins at each lane. `records`
  // are the vertex records (stride floats each) the triangles' vertices index.
  void load(const QuadBatch& b, const float* records, uint32_t stride);
  // Runs the shader for the loaded slots; `b.coverage[slot]` is each quad's 4-bit mask.
  interp::RunResult run(const QuadBatch& b);

  bool discarded(uint32_t lane) const { return interp::laneIn(batch_.discardedLanes(), lane); }
  interp::LaneMask discardedLanes() const { return batch_.discardedLanes(); }
  // Colour output for location `location` (0 .. 7), or nullopt when the shader has none.
  bool hasColorOutput(uint32_t location) const {
    return location < colorSlots_.size() && colorSlots_[location].variable;
  }
  glm::vec4 color(uint32_t location, uint32_t lane) const {
    const ColorSlot& slot = colorSlots_[location];
    if (slot.words != 4 || slot.variable->scalar != interp::ScalarKind::Float) return convertColor(slot, lane);
    const uint32_t* w = batch_.words(slot.variable->memoryOffset + slot.firstWord * uint32_t(interp::kLanes)) + lane;
    return glm::vec4(std::bit_cast<float>(w[0]), std::bit_cast<float>(w[interp::kLanes]),
                     std::bit_cast<float>(w[2 * interp::kLanes]), std::bit_cast<float>(w[3 * interp::kLanes]));
  }
  // The output at `location` as [component][lane] float bits when it is a float vec4, else null.
  const uint32_t* colorWords(uint32_t location) const {
    const ColorSlot& slot = colorSlots_[location];
    if (slot.words != 4 || slot.variable->scalar != interp::ScalarKind::Float) return nullptr;
    return batch_.words(slot.variable->memoryOffset + slot.firstWord * uint32_t(interp::kLanes));
  }
  bool writesDepth() const { return fragDepth_ != nullptr; }
  float depth(uint32_t lane) const;
  // gl_FragDepth of the four lanes of quad slot `slot` (writesDepth() only).
  f32x4 depthQuad(uint32_t slot) const { return loadF32x4(batch_.words(fragDepth_->memoryOffset) + slot * kQuadLanes); }
  uint32_t colorLocations() const { return static_cast<uint32_t>(colorSlots_.size()); }

 private:
  struct Varying {
    uint32_t memoryOffset;   // batch words of the fragment input slot
    uint32_t words;
    int32_t front = -1;      // float offset in the vertex record
    int32_t back = -1;       // two-sided colour: the back-facing record offset
    InterpolationMode mode;
  };
  void bindVaryings(const VertexOutputLayout& layout, const frontend::LinkResult& link, const RasterState& raster);
  // Per component of every varying, in order, of triangle t: {a0, a1 - a0, a2 - a0} to
  // interpolate, {value, 0, 0} for flat and unfed ones. Quads of one triangle come in runs,
  // so this is done once per run rather than once per quad.
  void computeCoefficients(const SetupTriangle& t, const float* records, uint32_t stride);
  // Loads `chunks` times laneCount<V> lanes of `b` from `base` on, all of triangle `t`: V is
  // a quad vector or a wide one (quad_simd.hpp).
  template <class V>
  void loadLanes(const QuadBatch& b, uint32_t base, uint32_t chunks, const SetupTriangle& t);

  std::shared_ptr<const interp::Module> module_;
  interp::Batch batch_;
  std::vector<Varying> varyings_;
  // Rewritten per triangle, by this stage's thread only: lines of their own (see CacheLineVector).
  interp::CacheLineVector<float> coefficients_;  // computeCoefficients(): 3 floats per varying component
  interp::CacheLineVector<uint8_t> constant_;     // per varying: flat or unfed, so {value, 0, 0}
  const SetupTriangle* coefficientsOf_ = nullptr;
  bool twoSided_ = false;
  const interp::InterfaceVariable* fragCoord_ = nullptr;
  const interp::InterfaceVariable* frontFacing_ = nullptr;
  const interp::InterfaceVariable* pointCoord_ = nullptr;
  const interp::InterfaceVariable* fragDepth_ = nullptr;
  struct ColorSlot {
    const interp::InterfaceVariable* variable = nullptr;
    uint32_t firstWord = 0;
    uint32_t words = 0;
  };
  glm::vec4 convertColor(const ColorSlot& slot, uint32_t lane) const;  // not a float vec4
  std::vector<ColorSlot> colorSlots_;  // by location
};

}  // namespace pipette::pipeline
