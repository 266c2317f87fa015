// The boundary between the interpreter's image instructions and whatever owns textures.
// The interpreter knows nothing of texture storage: it gathers per-lane coordinates and
// derivatives and asks a SampledImage to filter them. pipeline/texture implements it.
#pragma once
#include <array>
#include <cstdint>

#include "interpreter/lanes.hpp"

namespace pipette::interp {

enum class ImageDim : uint8_t { Dim1D, Dim2D, Dim3D, Cube, Rect, Buffer };

// One sampling request for a whole batch; arrays are [component][lane].
struct SampleRequest {
  uint32_t coordCount = 0;                  // 1..4, including the array layer when arrayed
  std::array<std::array<float, kLanes>, 4> coord{};
  bool hasDref = false;                     // depth comparison reference (shadow samplers)
  std::array<float, kLanes> dref{};
  bool explicitLod = false;                 // textureLod / vertex stage: lod given, no derivatives
  std::array<float, kLanes> lod{};
  bool hasBias = false;
  std::array<float, kLanes> bias{};
  bool hasGrad = false;                     // textureGrad, or implicit LOD from quad differences
  std::array<std::array<float, kLanes>, 3> ddx{}, ddy{};
  bool hasOffset = false;
  std::array<std::array<int32_t, kLanes>, 3> offset{};
  bool hasMinLod = false;
  std::array<float, kLanes> minLod{};
  bool integerCoords = false;               // texelFetch: coord holds int bits, lod is an int level
  int32_t gatherComponent = -1;             // textureGather: the component of the 4 texels (0..3)
  LaneMask lanes = 0;                       // lanes whose result matters
};

// Results are 4 components per lane, as raw 32-bit words (float, int or uint by the format).
using SampleResult = std::array<std::array<uint32_t, kLanes>, 4>;

class SampledImage {
 public:
  virtual ~SampledImage() = default;
  virtual ImageDim dim() const = 0;
  virtual bool arrayed() const = 0;
  // Filtered (or fetched) texels for the lanes in req.lanes.
  virtual void sample(const SampleRequest& req, SampleResult& out) const = 0;
  // textureSize at a level: width, height, depth or layers (unused components 0).
  virtual std::array<int32_t, 3> size(int32_t level) const = 0;
  virtual int32_t levels() const = 0;
  // textureQueryLod: out[0] the mip level that would be accessed, out[1] the computed LOD
  // relative to the base level (float bits). The default answers (0, 0).
  virtual void queryLod(const SampleRequest& req, SampleResult& out) const {
    for (auto& component : out) component.fill(0u);
    (void)req;
  }
};

}  // namespace pipette::interp
