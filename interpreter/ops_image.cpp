// Image instructions: sampling (implicit and explicit level of detail, depth comparison,
// projection, offsets, gradients), texel fetch, gathers, and size and level queries. The interpreter only
// gathers per-lane operands into a SampleRequest; filtering belongs to the SampledImage
// (pipeline/texture). Implicit LOD comes from quad differences of the coordinates, exactly
// as a GPU derives it from the 2x2 quad.
#include <cstring>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

enum SampleFlags : uint16_t {
  kDref = 1, kProj = 2, kExplicit = 4, kFetch = 8, kGather = 16, kQueryLod = 32,
};

// extra layout for sampling instructions.
enum ExtraSlot : uint32_t {
  kMask, kBias, kLod, kGradX, kGradY, kOffset, kMinLod, kCoordWords, kDrefReg, kComponentReg, kSlots
};

const SampledImage* imageFor(const ExecState& s, uint32_t handle) {
  return handle < s.imageCount ? s.images[handle] : nullptr;
}

void gatherCoordinates(ExecState& s, const Instruction& in, const uint32_t* e,
                       SampleRequest& req) {
  const uint32_t coordWords = e[kCoordWords];
  const bool proj = in.aux & kProj;
  req.coordCount = proj ? coordWords - 1 : coordWords;
  const float* coord = s.creg<float>(in.b);
  for (uint32_t c = 0; c < req.coordCount; ++c)
    for (uint32_t l = 0; l < kLanes; ++l) req.coord[c][l] = coord[c * kLanes + l];
  if (in.aux & kDref) {
    req.hasDref = true;
    const float* dref = s.creg<float>(e[kDrefReg]);
    for (uint32_t l = 0; l < kLanes; ++l) req.dref[l] = dref[l];
  }
  if (proj) {  // divide by q (the last coordinate), the reference too
    const float* q = coord + (coordWords - 1) * kLanes;
    for (uint32_t l = 0; l < kLanes; ++l) {
      float inv = 1.0f / q[l];
      for (uint32_t c = 0; c < req.coordCount; ++c) req.coord[c][l] *= inv;
      if (req.hasDref) req.dref[l] *= inv;
    }
  }
}

void gatherOperands(ExecState& s, const Instruction& in, const uint32_t* e, SampleRequest& req) {
  const uint32_t mask = e[kMask];
  auto copyScalar = [&](uint32_t reg, std::array<float, kLanes>& out) {
    std::memcpy(out.data(), s.regs + reg, sizeof(float) * kLanes);
  };
  if (mask & spv::ImageOperandsBiasMask) { req.hasBias = true; copyScalar(e[kBias], req.bias); }
  if (mask & spv::ImageOperandsLodMask) { req.explicitLod = true; copyScalar(e[kLod], req.lod); }
  if (mask & spv::ImageOperandsMinLodMask) { req.hasMinLod = true; copyScalar(e[kMinLod], req.minLod); }
  if (mask & spv::ImageOperandsGradMask) {
    req.hasGrad = true;
    for (uint32_t c = 0; c < in.d && c < 3; ++c) {
      std::memcpy(req.ddx[c].data(), s.regs + e[kGradX] + c * kLanes, sizeof(float) * kLanes);
      std::memcpy(req.ddy[c].data(), s.regs + e[kGradY] + c * kLanes, sizeof(float) * kLanes);
    }
  } else if (!req.explicitLod && !(in.aux & kFetch)) {
    if (s.module->stage == Stage::Fragment) {
      // Implicit LOD: coarse quad differences of the (projected) coordinates.
      req.hasGrad = true;
      for (uint32_t c = 0; c < in.d && c < 3; ++c)
        for (uint32_t l = 0; l < kLanes; ++l) {
          uint32_t q = l & ~3u;
          req.ddx[c][l] = req.coord[c][q + 1] - req.coord[c][q];
          req.ddy[c][l] = req.coord[c][q + 2] - req.coord[c][q];
        }
    } else {
      req.explicitLod = true;  // no derivatives outside fragment shaders: level 0
    }
  }
  if (mask & (spv::ImageOperandsConstOffsetMask | spv::ImageOperandsOffsetMask)) {
    req.hasOffset = true;
    for (uint32_t c = 0; c < in.d && c < 3; ++c)
      std::memcpy(req.offset[c].data(), s.regs + e[kOffset] + c * kLanes, sizeof(int32_t) * kLanes);
  }
}

// in.a sampled image, in.b coordinate, in.d the image's coordinate dimensions (no layer),
// in.n result words, in.aux SampleFlags, extra: ExtraSlot layout.
void opSample(ExecState& s, const Instruction& in) {
  const uint32_t* e = s.module->extra.data() + in.extra;
  const uint32_t* handle = s.creg<uint32_t>(in.a);
  SampleRequest req;
  req.lanes = s.active;
  req.integerCoords = in.aux & kFetch;
  gatherCoordinates(s, in, e, req);
  gatherOperands(s, in, e, req);
  if (req.integerCoords && (e[kMask] & spv::ImageOperandsLodMask)) req.explicitLod = true;
  if (in.aux & kGather)  // the component is a constant: every lane holds the same value
    req.gatherComponent = e[kComponentReg] == kNoReg ? 0 : s.creg<int32_t>(e[kComponentReg])[0];
  SampleResult result{};
  // All lanes of a draw normally use one sampler; group lanes by handle otherwise.
  LaneMask remaining = s.active;
  while (remaining) {
    uint32_t first = static_cast<uint32_t>(__builtin_ctz(remaining));
    uint32_t h = handle[first];
    LaneMask group = 0;
    for (uint32_t l = 0; l < kLanes; ++l)
      if (laneIn(remaining, l) && handle[l] == h) group |= 1u << l;
    remaining &= ~group;
    const SampledImage* image = imageFor(s, h);
    SampleResult part{};
    if (image) {
      req.lanes = group;
      if (in.aux & kQueryLod) image->queryLod(req, part);
      else image->sample(req, part);
    } else if (in.aux & (kQueryLod | kGather)) {
      // an unbound sampler: queries and gathers read zeros
    } else {  // an unbound sampler reads (0, 0, 0, 1), as in OpenGL
      for (uint32_t l = 0; l < kLanes; ++l) part[3][l] = 0x3f800000u;
    }
    for (uint32_t c = 0; c < 4; ++c)
      for (uint32_t l = 0; l < kLanes; ++l)
        if (laneIn(group, l)) result[c][l] = part[c][l];
  }
  writeLanes<uint32_t>(s, in.result, in.n,
                       [&](uint32_t c, uint32_t l) { return result[c][l]; });
}

// textureSize / imageSize: in.a image, in.b lod register (or kNoReg), in.n result words.
void opQuerySize(ExecState& s, const Instruction& in) {
  const uint32_t* handle = s.creg<uint32_t>(in.a);
  const int32_t* lod = in.b == kNoReg ? nullptr : s.creg<int32_t>(in.b);
  int32_t out[3][kLanes] = {};
  for (uint32_t l = 0; l < kLanes; ++l) {
    const SampledImage* image = laneIn(s.active, l) ? imageFor(s, handle[l]) : nullptr;
    if (!image) continue;
    std::array<int32_t, 3> size = image->size(lod ? lod[l] : 0);
    for (uint32_t c = 0; c < 3; ++c) out[c][l] = size[c];
  }
  writeLanes<int32_t>(s, in.result, in.n, [&](uint32_t c, uint32_t l) { return out[c][l]; });
}

void opQueryLevels(ExecState& s, const Instruction& in) {
  const uint32_t* handle = s.creg<uint32_t>(in.a);
  int32_t out[kLanes] = {};
  for (uint32_t l = 0; l < kLanes; ++l)
    if (const SampledImage* image = laneIn(s.active, l) ? imageFor(s, handle[l]) : nullptr)
      out[l] = image->levels();
  writeLanes<int32_t>(s, in.result, 1, [&](uint32_t, uint32_t l) { return out[l]; });
}

void opHandleCopy(ExecState& s, const Instruction& in) { copyLanes(s, in.result, in.a, 1); }

uint32_t coordinateDimensions(const Type& image) {
  switch (image.dim) {
    case ImageDim::Dim1D: case ImageDim::Buffer: return 1;
    case ImageDim::Dim2D: case ImageDim::Rect: return 2;
    default: return 3;
  }
}

void lowerSample(Decoder& d, const RawInstruction& ri, uint16_t flags) {
  uint32_t imageId = ri.operand(3), coordId = ri.operand(4);
  uint32_t next = 5;
  std::vector<uint32_t> extra(kSlots, kNoReg);
  if (flags & kDref) extra[kDrefReg] = d.reg(ri.operand(next++));
  else if (flags & kGather) extra[kComponentReg] = d.reg(ri.operand(next++));
  uint32_t mask = next < ri.wordCount ? ri.w[next++] : 0;
  extra[kMask] = mask;
  auto take = [&](uint32_t bit, ExtraSlot slot) {
    if (mask & bit) extra[slot] = d.reg(ri.operand(next++));
  };
  take(spv::ImageOperandsBiasMask, kBias);
  take(spv::ImageOperandsLodMask, kLod);
  if (mask & spv::ImageOperandsGradMask) {
    extra[kGradX] = d.reg(ri.operand(next++));
    extra[kGradY] = d.reg(ri.operand(next++));
  }
  take(spv::ImageOperandsConstOffsetMask, kOffset);
  take(spv::ImageOperandsOffsetMask, kOffset);
  if (mask & (spv::ImageOperandsConstOffsetsMask | spv::ImageOperandsSampleMask)) {
    d.refuse(ri, "textureGatherOffsets and multisample fetches are not implemented");
    return;
  }
  take(spv::ImageOperandsMinLodMask, kMinLod);
  extra[kCoordWords] = d.wordsOf(coordId);
  const Type& image = d.type(d.typeOf(imageId));
  Instruction& in = d.emit(ri, opSample, d.defineResult(ri.operand(1), ri.operand(2)));
  in.a = d.reg(imageId);
  in.b = d.reg(coordId);
  in.d = coordinateDimensions(image);
  in.n = d.type(ri.operand(1)).words;
  in.aux = flags;
  in.extra = d.addExtra(extra);
  in.extraCount = kSlots;
}

}  // namespace

bool lowerImage(Decoder& d, const RawInstruction& ri) {
  switch (ri.op) {
    case spv::OpSampledImage: case spv::OpImage: {
      Instruction& in = d.emit(ri, opHandleCopy, d.defineResult(ri.operand(1), ri.operand(2)));
      in.a = d.reg(ri.operand(3));
      return true;
    }
    case spv::OpImageSampleImplicitLod: lowerSample(d, ri, 0); return true;
    case spv::OpImageSampleExplicitLod: lowerSample(d, ri, kExplicit); return true;
    case spv::OpImageSampleDrefImplicitLod: lowerSample(d, ri, kDref); return true;
    case spv::OpImageSampleDrefExplicitLod: lowerSample(d, ri, kDref | kExplicit); return true;
    case spv::OpImageSampleProjImplicitLod: lowerSample(d, ri, kProj); return true;
    case spv::OpImageSampleProjExplicitLod: lowerSample(d, ri, kProj | kExplicit); return true;
    case spv::OpImageSampleProjDrefImplicitLod: lowerSample(d, ri, kProj | kDref); return true;
    case spv::OpImageSampleProjDrefExplicitLod:
      lowerSample(d, ri, kProj | kDref | kExplicit);
      return true;
    case spv::OpImageFetch: lowerSample(d, ri, kFetch); return true;
    case spv::OpImageQuerySizeLod: case spv::OpImageQuerySize: {
      Instruction& in = d.emit(ri, opQuerySize, d.defineResult(ri.operand(1), ri.operand(2)));
      in.a = d.reg(ri.operand(3));
      in.b = ri.op == spv::OpImageQuerySizeLod ? d.reg(ri.operand(4)) : kNoReg;
      in.n = d.type(ri.operand(1)).words;
      return true;
    }
    case spv::OpImageQueryLevels: {
      Instruction& in = d.emit(ri, opQueryLevels, d.defineResult(ri.operand(1), ri.operand(2)));
      in.a = d.reg(ri.operand(3));
      return true;
    }
    case spv::OpImageGather: lowerSample(d, ri, kGather); return true;
    case spv::OpImageDrefGather: lowerSample(d, ri, kGather | kDref); return true;
    case spv::OpImageQueryLod: lowerSample(d, ri, kQueryLod); return true;
    case spv::OpImageRead: case spv::OpImageWrite:
      d.refuse(ri, std::string(opcodeName(ri.op)) + " (image load/store) is not implemented yet");
      return true;
    default:
      return false;
  }
}

}  // namespace pipette::interp
