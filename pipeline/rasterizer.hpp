// Coverage: bins set-up triangles into screen tiles, then walks each tile's triangles in
// submission order and emits 2x2 quads with a 4-bit coverage mask. Tiles own disjoint pixels,
// so they can run on any number of threads with identical results.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "pipeline/triangle_setup.hpp"

namespace pipette::pipeline {

// A 2x2 quad at (x, y), both even; coverage bit i is lane i (0 1 / 2 3, lanes 2, 3 at y + 1).
// Lanes not covered are helper lanes when the quad is shaded. Trivial, so a QuadList can grow
// without writing anything.
struct Quad {
  int32_t x, y;
  const SetupTriangle* triangle;  // in a span given to binTriangles/binChunk
  uint8_t coverage;
};

// An allocator whose value-initialization leaves trivial elements as they are: resize()
// only reserves room, which the rasterizer then fills.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialization: nothing for a trivial U
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using QuadList = std::vector<Quad, UninitializedAllocator<Quad>>;

class Rasterizer {
 public:
  static constexpr int32_t kTileSize = 64;  // pixels; even, so quads never straddle tiles

  Rasterizer(uint32_t width, uint32_t height);

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  uint32_t tilesX() const { return tilesX_; }
  uint32_t tilesY() const { return tilesY_; }
  uint32_t tileCount() const { return tilesX_ * tilesY_; }

  // The pixels of tile `tile`, inclusive.
  void tileRect(uint32_t tile, uint32_t& x0, uint32_t& y0, uint32_t& x1, uint32_t& y1) const {
    x0 = tile % tilesX_ * uint32_t(kTileSize);
    y0 = tile / tilesX_ * uint32_t(kTileSize);
    x1 = std::min(x0 + uint32_t(kTileSize), width_) - 1;
    y1 = std::min(y0 + uint32_t(kTileSize), height_) - 1;
  }

  // Records, for every tile, the triangles whose bounding box touches it, in order.
  void binTriangles(std::span<const SetupTriangle> triangles);
  // The same for triangles set up in `chunks` consecutive parts: resetBins(chunks), then
  // binChunk(k, part k) for each k, concurrently if wanted (each chunk has its own bins).
  // A tile's triangles are then those of chunk 0, then chunk 1, ...: submission order.
  void resetBins(unsigned chunks);
  void binChunk(unsigned chunk, std::span<const SetupTriangle> triangles);
  // Appends the quads of tile `tile` to `out`: triangle by triangle in binning order, then
  // quad rows bottom to top, left to right. The binned triangles must still be in place.
  void rasterizeTile(uint32_t tile, QuadList& out) const;
  // Every tile in order (single thread): tile rows bottom to top, tiles left to right.
  void rasterizeAll(QuadList& out) const;

 private:
  void rasterizeTriangle(const SetupTriangle& t, int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                         QuadList& out) const;

  uint32_t width_, height_, tilesX_, tilesY_;
  unsigned chunks_ = 0;
  std::vector<std::vector<const SetupTriangle*>> bins_;  // chunk * tileCount() + tile

};

}  // namespace pipette::pipeline
