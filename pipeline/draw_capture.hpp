// What a debug run asks of the renderer: list every fragment that reaches one pixel (draw,
// primitive, depth, fate, the colour the target held after it), and attach a TraceRecorder to
// the one interpreter batch that shades a chosen fragment of that pixel, or that runs a chosen
// vertex. The renderer only checks whether a capture is set (once per batch); the recorder
// only observes the run, so a captured draw writes exactly the pixels an uncaptured one does.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec4.hpp>

#include "interpreter/debug/recording.hpp"
#include "interpreter/debug/trace_recorder.hpp"

namespace pipette::pipeline {

// What became of one fragment at the captured pixel.
enum class FragmentFate : uint8_t {
  Written,      // passed the depth test and was merged into the colour target
  DepthFailed,  // failed the depth test (its colour was shaded, then dropped)
  Discarded,    // the shader discarded it
};

struct PixelFragment {
  uint32_t draw = 0;       // which Renderer::draw call since the capture was set (0 first)
  uint32_t primitive = 0;  // the draw's primitive (AssembledPrimitive index: triangle, line or point)
  float depth = 0;         // window z the depth test compared (gl_FragDepth when the shader writes it)
  float oneOverW = 1;      // gl_FragCoord.w: 1/w interpolated at the pixel centre
  FragmentFate fate = FragmentFate::Written;
  bool frontFacing = true;
  glm::vec4 shaded{0.0f};  // the shader's colour output at location 0 (zero when it has none)
  glm::vec4 after{0.0f};   // colour target 0 at the pixel once this fragment was merged
  bool final = false;      // the last Written fragment: the one that wrote the final colour
};

class DrawCapture {
 public:
  enum class Stage : uint8_t { Fragment, Vertex };

  // A fragment capture of window pixel (x, y) (x right, y UP, as the rasterizer counts; a PNG's
  // row r is window y = height - 1 - r). `hookFragment`: the index in draw order of the
  // fragment at that pixel to record; nullopt: every fragment at the pixel, as far as one
  // batch run can be recorded once (two fragments of the pixel in one batch: the first).
  static DrawCapture fragment(uint32_t x, uint32_t y, std::optional<uint32_t> hookFragment);
  // A vertex capture: vertex `vertex` (an index into the draw's vertices, instance 0) of draw
  // `draw` (counted from 0 since the capture was set).
  static DrawCapture vertex(uint32_t vertex, uint32_t draw);

  Stage stage() const { return stage_; }
  uint32_t x() const { return x_; }
  uint32_t y() const { return y_; }
  uint32_t vertexIndex() const { return vertex_; }
  uint32_t drawIndex() const { return draw_; }
  std::optional<uint32_t> hookFragment() const { return hookFragment_; }

  // Results, once the draws are done.
  const std::vector<PixelFragment>& fragments() const { return fragments_; }
  uint32_t drawsSeen() const { return drawsSeen_; }
  // The vertex's recording, or fragment `fragment`'s (when it was recorded); the capture
  // gives it away.
  bool recorded(uint32_t fragment = 0) const {
    return stage_ == Stage::Vertex ? recording_.has_value() : fragment < recordings_.size() && recordings_[fragment];
  }
  interp::debug::Recording takeRecording(uint32_t fragment = 0) {
    return stage_ == Stage::Vertex ? std::move(*recording_) : std::move(*recordings_[fragment]);
  }
  // The hooked invocation's lane in its batch and, for a vertex, its clip-space gl_Position
  // as the renderer stored it in the vertex record.
  uint32_t hookedLane() const { return hookedLane_; }
  glm::vec4 vertexPosition() const { return vertexPosition_; }

  // --- Called by the renderer ---
  void endDraw() { ++drawsSeen_; }
  uint32_t currentDraw() const { return drawsSeen_; }
  // Whether the fragment quad at (qx, qy) with `coverage` holds the pixel; its lane (0..3) if so.
  std::optional<uint32_t> laneOfPixel(int32_t qx, int32_t qy, uint32_t coverage) const;
  // A fragment at the pixel is about to be shaded (in draw order): its index, and whether it
  // is the one to hook (then attach() comes next).
  uint32_t addFragment(const PixelFragment& f) {
    fragments_.push_back(f);
    recordings_.emplace_back();
    return uint32_t(fragments_.size() - 1);
  }
  PixelFragment& fragmentAt(uint32_t index) { return fragments_[index]; }
  // Whether to record fragment `index` (one recorder per batch run: none is attached yet).
  bool wantsHook(uint32_t index) const { return !recorder_ && (!hookFragment_ || *hookFragment_ == index); }
  // Reads only what stays fixed during a draw: the vertex stage's threads ask concurrently,
  // and exactly one of them holds the vertex.
  bool wantsVertex(uint32_t firstVertex, uint32_t count) const {
    return stage_ == Stage::Vertex && drawsSeen_ == draw_ && vertex_ >= firstVertex && vertex_ < firstVertex + count;
  }
  // A recorder for lane `lane` of a batch running `module`; the caller sets it as the batch's
  // hook for one run, then calls detach() with the run's result.
  // `fragment`: the index of the fragment recorded (fragment captures).
  interp::DebugHook* attach(std::shared_ptr<const interp::Module> module, uint32_t lane, uint32_t fragment = 0);
  void detach(const interp::RunResult& result);
  void setVertexPosition(const glm::vec4& p) { vertexPosition_ = p; }
  // After the last draw: marks the fragment that wrote the final colour.
  void markFinal();

 private:
  Stage stage_ = Stage::Fragment;
  uint32_t x_ = 0, y_ = 0, vertex_ = 0, draw_ = 0;
  std::optional<uint32_t> hookFragment_;
  std::vector<PixelFragment> fragments_;
  uint32_t drawsSeen_ = 0;
  uint32_t hookedLane_ = 0;
  glm::vec4 vertexPosition_{0.0f};
  std::unique_ptr<interp::debug::TraceRecorder> recorder_;
  uint32_t recordedFragment_ = 0;  // the one recorder_ records
  std::optional<interp::debug::Recording> recording_;                // the vertex's
  std::vector<std::optional<interp::debug::Recording>> recordings_;  // per fragment
};

}  // namespace pipette::pipeline
