// DrawCapture: the selection a debug run gives the renderer, and the fragments and recording
// it gets back (draw_capture.hpp).
#include "pipeline/draw_capture.hpp"

namespace pipette::pipeline {

DrawCapture DrawCapture::fragment(uint32_t x, uint32_t y, std::optional<uint32_t> hookFragment) {
  DrawCapture c;
  c.stage_ = Stage::Fragment;
  c.x_ = x;
  c.y_ = y;
  c.hookFragment_ = hookFragment;
  return c;
}

DrawCapture DrawCapture::vertex(uint32_t vertex, uint32_t draw) {
  DrawCapture c;
  c.stage_ = Stage::Vertex;
  c.vertex_ = vertex;
  c.draw_ = draw;
  return c;
}

// Quad lanes are 0 1 / 2 3 with lanes 2, 3 one row up (rasterizer.hpp).
std::optional<uint32_t> DrawCapture::laneOfPixel(int32_t qx, int32_t qy, uint32_t coverage) const {
  if (stage_ != Stage::Fragment) return std::nullopt;
  const int32_t dx = int32_t(x_) - qx, dy = int32_t(y_) - qy;
  if (dx < 0 || dx > 1 || dy < 0 || dy > 1) return std::nullopt;
  const uint32_t lane = uint32_t(dy * 2 + dx);
  if (!((coverage >> lane) & 1u)) return std::nullopt;
  return lane;
}

interp::DebugHook* DrawCapture::attach(std::shared_ptr<const interp::Module> module, uint32_t lane, uint32_t fragment) {
  hookedLane_ = lane;
  recordedFragment_ = fragment;
  recorder_ = std::make_unique<interp::debug::TraceRecorder>(std::move(module), lane);
  return recorder_.get();
}

void DrawCapture::detach(const interp::RunResult& result) {
  if (!recorder_) return;
  if (stage_ == Stage::Vertex) recording_ = recorder_->finish(result);
  else recordings_[recordedFragment_] = recorder_->finish(result);
  recorder_.reset();
}

void DrawCapture::markFinal() {
  for (PixelFragment& f : fragments_) f.final = false;
  for (size_t i = fragments_.size(); i-- > 0;)
    if (fragments_[i].fate == FragmentFate::Written) {
      fragments_[i].final = true;
      break;
    }
}

}  // namespace pipette::pipeline
