// Renderer::draw(): the pipeline in the order a triangle travels. draw() comes first and reads
// as the table of contents; then what a draw keeps from one draw to the next; then each phase,
// in the order it runs, its steps after it in the same order. Every phase runs on the
// renderer's threads: vertices and primitives in contiguous parts joined in part order, tiles
// handed out to workers with interpreter batches of their own. Within a tile, quads are shaded
// and merged in submission order, kQuadsPerBatch quads a batch, so the image is the same for
// any thread count.
#include "pipeline/renderer.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <optional>
#include <span>

#include "interpreter/denormals.hpp"
#include "pipeline/clip_vertex.hpp"
#include "pipeline/clipper.hpp"
#include "pipeline/fragment_stage.hpp"
#include "pipeline/interpolation.hpp"
#include "pipeline/noperspective_clip.hpp"
#include "pipeline/output_merger.hpp"
#include "pipeline/parallel_chunks.hpp"
#include "pipeline/primitive_assembly.hpp"
#include "pipeline/rasterizer.hpp"
#include "pipeline/triangle_setup.hpp"
#include "pipeline/vertex_color_clamp.hpp"
#include "pipeline/vertex_fetch.hpp"
#include "pipeline/vertex_stage.hpp"

namespace pipette::pipeline {

struct SetupChunk;
struct TileWorker;

namespace {

// What every phase of one draw reads: the call and its program, the target, the renderer's
// settings, and the arrays it keeps from draw to draw (Renderer::Scratch, below).
struct DrawContext {
  const DrawCall& call;
  const ShaderProgram& program;
  Framebuffer& framebuffer;
  Renderer::Scratch& s;
  unsigned threads;
  uint64_t budget;
  std::vector<uint32_t>* overdraw;
  DrawCapture* capture;  // a debug run's (draw_capture.hpp), usually null
};
struct SetupContext;
struct TileClears;
struct FragmentContext;

// The phases and their steps, in the order they run and are defined below.
// 1. Vertex fetch and the vertex stage.
bool shadeVertices(const DrawContext& d, DrawResult& result);
interp::RunResult runVertexStages(const DrawContext& d);
bool writesClipDistance(const frontend::CompiledShader& vs);
// 2. Primitive assembly.
void assembleAllPrimitives(const DrawContext& d, DrawResult& result);
// 3. Clipping, the perspective divide and viewport transform, culling, set-up, binning.
uint64_t setUpAndBin(const DrawContext& d);
void transformVertices(const SetupContext& c, Renderer::Scratch& s, unsigned parts);
void setUpPart(const SetupContext& c, std::span<const AssembledPrimitive> primitives, SetupChunk& chunk);
void setUpPrimitive(const SetupContext& c, SetupChunk& chunk, const AssembledPrimitive& p);
void setUpTriangle(const SetupContext& c, SetupChunk& chunk, std::array<uint32_t, 3> v, uint32_t provoking);
uint64_t joinAndBin(const SetupContext& c, Renderer::Scratch& s, unsigned parts);
// 4. Per tile: rasterization, early depth, the fragment stage, late depth, blending.
void shadeFragments(const DrawContext& d, DrawResult& result);
void prepareTileWorkers(const DrawContext& d, unsigned workers);
void shadeTiles(const FragmentContext& c, Renderer::Scratch& s, unsigned workers);
void shadeTile(const FragmentContext& c, TileWorker& w, uint32_t tile);
bool shadeQuads(const FragmentContext& c, TileWorker& w, OutputMerger& merger, const Quad* quads, uint32_t count);
void mergeQuads(const FragmentContext& c, TileWorker& w, OutputMerger& merger);
bool noteCapturedFragments(const FragmentContext& c, TileWorker& w);
void noteCapturedFates(const FragmentContext& c, TileWorker& w);
void collectTileResults(const Renderer::Scratch& s, unsigned workers, DrawResult& result);

}  // namespace

DrawResult Renderer::draw(const DrawCall& call, Framebuffer& framebuffer) {
  DrawResult result;
  if (!call.program || !call.program->vertex || !call.program->fragment) {
    result.ok = false;
    result.error = "draw call without a linked program";
    return result;
  }
  if (call.instanceCount == 0) return result;  // GL draws nothing
  const DrawContext d{call, *call.program, framebuffer, *scratch_, threads_, budget_, overdraw_, capture_};
  // 1. Vertex fetch and the vertex stage: every vertex the draw uses, shaded once per instance
  //    into a record (clip position, clip distances, varyings); then what GL does to a vertex
  //    after its shader (clip distances from gl_ClipVertex, the legacy colour clamp).
  if (!shadeVertices(d, result)) {
    if (capture_) capture_->endDraw();
    return result;
  }
  // 2. Primitive assembly: the topology makes points, lines and triangles of the vertices.
  assembleAllPrimitives(d, result);
  // 3. Clipping (in clip space, every varying with it), the perspective divide and the
  //    viewport transform, culling and triangle set-up, then binning into tiles. The divide
  //    and the viewport transform are done first, once per vertex instead of once per
  //    triangle corner: a vertex is shared by about six triangles (see setUpAndBin).
  result.stats.trianglesRasterized = setUpAndBin(d);
  // 4. Tile by tile: rasterization into 2x2 quads, early depth, the fragment stage, late depth
  //    and blending (the output merger).
  shadeFragments(d, result);
  if (capture_) capture_->endDraw();
  return result;
}

// What a draw keeps ------------------------------------------------------------------------

// Phase 3's work on one contiguous part of a draw's primitives. Vertices that clipping creates
// go to `extraRecords` first, numbered from the draw's vertex count on, and join the shared
// records (renumbered) once every part is done, so parts can be set up on separate threads.
struct alignas(64) SetupChunk {
  std::vector<SetupTriangle> triangles;
  std::vector<float> extraRecords;
  ClippedPolygon polygon;
  std::optional<Clipper> clipper;
};

// One worker's share of phase 4: its own batch, quads and counters. Aligned to cache lines, so
// that one worker updating its counters never invalidates the line another worker reads its
// stage pointer from (false sharing cost more than a second thread gained).
struct alignas(64) TileWorker {
  std::unique_ptr<FragmentStage> stage;
  QuadList quads;
  DrawStats stats;
  uint32_t failedTile = ~0u;
  std::string error;
  // Fixed for the draw: the colour targets written, and for each one that takes plain stores
  // (takesPlainStores) the shader output to convert straight from.
  uint32_t targets = 0;
  std::array<const uint32_t*, kMaxColorTargets> plainOutputs{};
  // Per batch: the quads being shaded, and each plain target's pixels packed from them.
  QuadBatch batch;
  // A debug run: per slot of the batch, the index of the captured pixel's fragment it holds
  // (-1: none), and that fragment's lane in the quad.
  std::array<int32_t, interp::kQuadsPerBatch> captured{};
  std::array<uint8_t, interp::kQuadsPerBatch> capturedLane{};
  std::array<uint8_t, interp::kQuadsPerBatch> merged{};  // the lanes that passed depth and discard
  alignas(64) std::array<std::array<uint32_t, interp::kLanes>, kMaxColorTargets> packed{};
};

// Everything a draw needs beyond its inputs, kept from draw to draw so that a steady stream
// of draws allocates nothing: arrays keep their capacity, and the shader stages (with their
// interpreter batches) are reused while the program stays the same. In phase order.
struct Renderer::Scratch {
  std::unique_ptr<WorkerPool> pool;  // started by the first draw that has use for it
  // 1. Vertex fetch and the vertex stage.
  std::vector<uint32_t> vertexIds;  // the vertices in the order the primitives use them
  uint32_t vertexCount = 0;         // vertices shaded per instance: the highest id + 1
  uint32_t recordCount = 0;         // vertexCount * instances: records before clipping adds any
  std::vector<VertexAttribute> attributes;
  std::vector<std::unique_ptr<VertexStage>> vertexStages;  // one per vertex part
  const interp::Module* vertexModule = nullptr;             // whose vertexStages are
  std::vector<interp::RunResult> vertexResults;
  VertexOutputLayout layout;
  std::vector<float> records;  // vertex v of instance i is record i * vertexCount + v
  // 2. Primitive assembly.
  std::vector<AssembledPrimitive> primitives;
  // 3. Clipping, set-up and binning.
  std::vector<SetupChunk> chunks;
  std::vector<uint32_t> chunkBases;
  std::vector<WindowVertex> windowVertices;  // per record, computed once
  std::vector<uint32_t> outcodes;            // per record: the clipper's outsideMask
  std::optional<Rasterizer> rasterizer;
  // 4. Rasterization and the fragment stage.
  std::vector<TileWorker> tileWorkers;
  // Per tile, whether a worker has taken it (and so done its deferred clears).
  std::unique_ptr<std::atomic<uint8_t>[]> tileTaken;
  size_t tileTakenSize = 0;
  const interp::Module* fragmentModule = nullptr;  // whose tileWorkers' stages are
};

Renderer::Renderer(unsigned threads) : threads_(std::max(1u, threads)), scratch_(std::make_unique<Scratch>()) {}
Renderer::~Renderer() = default;

namespace {

// Shared by the phases ---------------------------------------------------------------------

// The smallest share of vertices or primitives worth handing to another thread: waking a
// pool thread costs some tens of microseconds, and a thousand vertices or triangles take a
// few hundred.
constexpr size_t kMinimumPart = 1024;

std::string describeFailure(const interp::Module& module, const interp::RunResult& r, const char* stage) {
  std::string where = module.describeLine(r.sourceLine);
  return (where.empty() ? std::string(stage) + " shader" : where) + ": " + r.error;
}

// Stages are reused from draw to draw: what the last draw bound is dropped first.
void bindResources(interp::Batch& batch, const std::vector<UniformBinding>& uniforms,
                   const std::vector<ImageBinding>& images) {
  batch.unbindAll();
  for (const UniformBinding& u : uniforms)
    batch.bindBuffer(u.set, u.binding, std::as_bytes(std::span<const uint8_t>(u.bytes)));
  for (const ImageBinding& i : images) batch.bindImage(i.set, i.binding, i.arrayIndex, i.image);
}

// 1. Vertex fetch and the vertex stage -----------------------------------------------------

bool shadeVertices(const DrawContext& d, DrawResult& result) {
  Renderer::Scratch& s = d.s;
  if (d.threads > 1 && !s.pool) s.pool = std::make_unique<WorkerPool>(d.threads);  // for every phase
  s.vertexCount = fetchVertexIds(d.call.indices, d.call.firstVertex, d.call.vertexCount, s.vertexIds);
  bindAttributes(d.call.attributes, *d.program.vertex, s.attributes);
  const interp::RunResult r = runVertexStages(d);
  if (!r.ok) {
    result.ok = false;
    result.error = describeFailure(*d.program.vertex, r, "vertex");
    return false;
  }
  s.recordCount = s.vertexCount * d.call.instanceCount;
  result.stats.verticesShaded = s.recordCount;
  // Legacy user clip planes read gl_ClipVertex into clip distances (clip_vertex.hpp), and
  // GL_CLAMP_VERTEX_COLOR clamps the legacy colour outputs (vertex_color_clamp.hpp).
  applyClipVertex(d.call.clipPlanes, d.call.state.raster.clipDistancesEnabled, writesClipDistance(d.program.vertexShader),
                  s.recordCount, s.layout, s.records);
  clampVertexColors(s.layout, s.recordCount, s.records);
  return true;
}

// Vertices 0 .. vertexCount-1 of every instance, in parts of whole batches on up to
// `threads` threads, each part with a stage of its own. Reports the failure of the lowest part.
interp::RunResult runVertexStages(const DrawContext& d) {
  Renderer::Scratch& s = d.s;
  const interp::Module& module = *d.program.vertex;
  const uint32_t vertexCount = s.vertexCount, instances = d.call.instanceCount;
  const unsigned parts = chunkCount(d.threads, vertexCount, kMinimumPart);
  if (s.vertexModule != &module) {  // another shader: new stages
    s.vertexStages.clear();
    s.vertexModule = &module;
  }
  while (s.vertexStages.size() < parts) s.vertexStages.push_back(std::make_unique<VertexStage>(d.program.vertex));
  for (unsigned k = 0; k < parts; ++k) {
    s.vertexStages[k]->batch().setInstructionBudget(d.budget);
    bindResources(s.vertexStages[k]->batch(), d.call.vertexUniforms, d.call.vertexImages);
  }
  s.vertexResults.resize(parts);
  s.layout = s.vertexStages[0]->layout();
  // A vertex whose shader never writes gl_Position is at the clip-space origin, w = 0: the
  // clipper's w guard then drops it.
  s.records.assign(size_t(vertexCount) * instances * s.layout.clip.stride(), 0.0f);
  runChunks(s.pool.get(), vertexCount, parts, interp::kLanes, [&](unsigned k, size_t begin, size_t end) {
    interp::FlushDenormals flush;  // once for the part's batches, not per batch
    s.vertexResults[k] = s.vertexStages[k]->shadeRange(s.attributes, vertexCount, instances, uint32_t(begin),
                                                       uint32_t(end), s.records.data(), d.capture);
  });
  for (const interp::RunResult& r : s.vertexResults)
    if (!r.ok) return r;
  return {};
}

// Whether the vertex shader writes gl_ClipDistance itself (then gl_ClipVertex is not used).
bool writesClipDistance(const frontend::CompiledShader& vs) {
  for (const frontend::StageVariable& v : vs.reflection.outputs)
    if (v.builtIn == "ClipDistance" && v.used) return true;
  return false;
}

// 2. Primitive assembly ----------------------------------------------------------------------

// Assembly restarts with each instance (a strip does not join the next one's).
void assembleAllPrimitives(const DrawContext& d, DrawResult& result) {
  Renderer::Scratch& s = d.s;
  const DrawState& state = d.call.state;
  s.primitives.clear();
  assemblePrimitives(state.topology, state.raster.provokingVertex, s.vertexIds, s.primitives);
  for (uint32_t i = 1; i < d.call.instanceCount; ++i) {
    std::vector<uint32_t> ids(s.vertexIds);
    for (uint32_t& id : ids) id += i * s.vertexCount;
    assemblePrimitives(state.topology, state.raster.provokingVertex, ids, s.primitives);
  }
  result.stats.primitivesAssembled = s.primitives.size();
}

// 3. Clipping, the perspective divide and viewport transform, culling, set-up, binning -------

struct SetupContext {
  const DrawCall& call;
  const VertexOutputLayout& layout;
  ScissorRect scissor;
  const AssembledPrimitive* firstPrimitive;  // the draw's primitives: a triangle's primitive id is its offset
  const std::vector<float>& records;  // the vertex stage's records (clipped vertices not yet among them)
  uint32_t shaded;                    // how many records that is
  // Per record, computed once by transformVertices: its window position and its clipper
  // outsideMask.
  const WindowVertex* windows = nullptr;
  const uint32_t* outcodes = nullptr;
};

// GL's order is clip, then divide and viewport, then cull and set up. Here the divide and the
// viewport transform come first, for every shaded vertex at once (transformVertices): a vertex
// is shared by about six triangles, and a triangle wholly inside the clip volume, the common
// case, then only looks its corners up. Vertices that clipping creates are transformed as they
// are set up. A vertex behind the eye gets a meaningless window position, which nothing reads:
// the clipper never passes a triangle with such a corner unclipped.
//
// Set-up runs in `parts` parts on as many threads; then the clipped vertices are appended to
// the records in part order and the parts binned (in parallel again). Triangles and records
// come out as a single thread would make them.
uint64_t setUpAndBin(const DrawContext& d) {
  Renderer::Scratch& s = d.s;
  const Framebuffer& fb = d.framebuffer;
  if (!s.rasterizer || s.rasterizer->width() != fb.width() || s.rasterizer->height() != fb.height())
    s.rasterizer.emplace(fb.width(), fb.height());
  NoPerspectiveClipping noPerspective(s.layout, d.program.vertexShader.reflection);
  noPerspective.premultiply(s.records, s.recordCount);
  SetupContext c{d.call, s.layout, makeScissor(fb.width(), fb.height(), d.call.state.viewport), s.primitives.data(), s.records,
                 s.recordCount};
  const unsigned parts = chunkCount(d.threads, s.primitives.size(), kMinimumPart);
  const unsigned vertexParts = chunkCount(d.threads, c.shaded, kMinimumPart);
  if (s.chunks.size() < std::max(parts, vertexParts)) s.chunks.resize(std::max(parts, vertexParts));
  const RasterState& raster = d.call.state.raster;
  for (unsigned k = 0; k < std::max(parts, vertexParts); ++k) {
    SetupChunk& chunk = s.chunks[k];
    if (chunk.clipper) chunk.clipper->reset(s.layout.clip, raster.clipDistancesEnabled);
    else chunk.clipper.emplace(s.layout.clip, raster.clipDistancesEnabled);
  }
  transformVertices(c, s, vertexParts);
  c.windows = s.windowVertices.data();
  c.outcodes = s.outcodes.data();
  runChunks(s.pool.get(), s.primitives.size(), parts, 1, [&](unsigned k, size_t begin, size_t end) {
    setUpPart(c, std::span(s.primitives).subspan(begin, end - begin), s.chunks[k]);
  });
  const uint64_t triangles = joinAndBin(c, s, parts);
  noPerspective.restore(s.records, s.recordCount);
  return triangles;
}

// Each shaded vertex's window position (perspective divide, viewport, depth range) and clip
// codes, in `parts` parts.
void transformVertices(const SetupContext& c, Renderer::Scratch& s, unsigned parts) {
  const uint32_t stride = c.layout.clip.stride();
  s.windowVertices.resize(c.shaded);
  s.outcodes.resize(c.shaded);
  runChunks(s.pool.get(), c.shaded, parts, 1, [&](unsigned k, size_t begin, size_t end) {
    const Clipper& clipper = *s.chunks[k].clipper;
    for (size_t v = begin; v < end; ++v) {
      const float* record = c.records.data() + v * stride;
      s.outcodes[v] = clipper.outsideMask(record);
      s.windowVertices[v] = toWindow(record, c.call.state.viewport, c.call.state.depthRange);
    }
  });
}

// Vertex v's record: the vertex stage's, or one of this chunk's clipped vertices.
const float* recordOf(const SetupContext& c, const SetupChunk& chunk, uint32_t v) {
  const uint32_t stride = c.layout.clip.stride();
  return v < c.shaded ? c.records.data() + size_t(v) * stride
                      : chunk.extraRecords.data() + size_t(v - c.shaded) * stride;
}

// Appends the clipped polygon's new vertices to the chunk's records; returns the first's index.
uint32_t appendPolygon(const SetupContext& c, SetupChunk& chunk) {
  const uint32_t stride = c.layout.clip.stride();
  uint32_t base = c.shaded + static_cast<uint32_t>(chunk.extraRecords.size() / stride);
  chunk.extraRecords.insert(chunk.extraRecords.end(), chunk.polygon.data.begin(),
                            chunk.polygon.data.begin() + size_t(chunk.polygon.count) * stride);
  return base;
}

// Clipping and set-up of one part's primitives. Every triangle a primitive becomes (clipped
// pieces, a line's or a point's two halves) carries the primitive's id, for the debugger.
void setUpPart(const SetupContext& c, std::span<const AssembledPrimitive> primitives, SetupChunk& chunk) {
  chunk.triangles.clear();
  chunk.extraRecords.clear();
  for (const AssembledPrimitive& p : primitives) {
    const size_t first = chunk.triangles.size();
    setUpPrimitive(c, chunk, p);
    const uint32_t id = uint32_t(&p - c.firstPrimitive);
    for (size_t i = first; i < chunk.triangles.size(); ++i) chunk.triangles[i].primitive = id;
  }
}

// Clipping and set-up of one primitive. Clipped polygons append their new vertices to the
// chunk's records and are fanned from their first vertex; flat varyings keep the original
// provoking vertex. Lines and points are set up as pairs of triangles.
void setUpPrimitive(const SetupContext& c, SetupChunk& chunk, const AssembledPrimitive& p) {
  const RasterState& raster = c.call.state.raster;
  Clipper& clipper = *chunk.clipper;  // reset by setUpAndBin
  auto record = [&](uint32_t v) { return recordOf(c, chunk, v); };
  auto window = [&](uint32_t v) { return toWindow(record(v), c.call.state.viewport, c.call.state.depthRange); };
  if (p.vertexCount == 3) {
    ClipOutcome o = clipper.clipTriangle(record(p.vertex[0]), record(p.vertex[1]), record(p.vertex[2]),
                                         c.outcodes[p.vertex[0]], c.outcodes[p.vertex[1]], c.outcodes[p.vertex[2]],
                                         chunk.polygon);
    if (o == ClipOutcome::Inside) setUpTriangle(c, chunk, p.vertex, p.provoking);
    if (o != ClipOutcome::Clipped) return;
    uint32_t base = appendPolygon(c, chunk);
    for (uint32_t i = 1; i + 1 < chunk.polygon.count; ++i)
      setUpTriangle(c, chunk, {base, base + i, base + i + 1}, p.provoking);
  } else if (p.vertexCount == 2) {
    std::array<uint32_t, 2> v = {p.vertex[0], p.vertex[1]};
    ClipOutcome o = clipper.clipLine(record(v[0]), record(v[1]), chunk.polygon);
    if (o == ClipOutcome::Culled) return;
    if (o == ClipOutcome::Clipped) {
      uint32_t base = appendPolygon(c, chunk);
      v = {base, base + 1};
    }
    std::array<SetupTriangle, 2> halves;
    uint32_t n = setupLine(window(v[0]), window(v[1]), raster.lineWidth, v[0], v[1], p.provoking, c.scissor, halves);
    chunk.triangles.insert(chunk.triangles.end(), halves.begin(), halves.begin() + n);
  } else {
    if (!clipper.isPointVisible(record(p.vertex[0]))) return;
    float size = raster.pointSize;
    if (raster.programPointSize && c.layout.pointSizeOffset >= 0) size = record(p.vertex[0])[c.layout.pointSizeOffset];
    std::array<SetupTriangle, 2> halves;
    uint32_t n = setupPoint(window(p.vertex[0]), std::max(size, 1.0f), p.vertex[0], c.scissor, halves);
    chunk.triangles.insert(chunk.triangles.end(), halves.begin(), halves.begin() + n);
  }
}

// Culling and set-up of triangle v (triangle_setup.hpp), its corners' window positions looked
// up, or transformed now for vertices the clipper made.
void setUpTriangle(const SetupContext& c, SetupChunk& chunk, std::array<uint32_t, 3> v, uint32_t provoking) {
  std::array<WindowVertex, 3> w;
  for (int i = 0; i < 3; ++i)
    w[i] = v[i] < c.shaded ? c.windows[v[i]]
                           : toWindow(recordOf(c, chunk, v[i]), c.call.state.viewport, c.call.state.depthRange);
  // Set up in place at the end of the list, dropped again when there is nothing to draw.
  if (!setupTriangleInto(w, v, provoking, c.call.state.raster, c.scissor, chunk.triangles.emplace_back()))
    chunk.triangles.pop_back();
}

// The parts' clipped vertices appended to the records in part order (part k's clipped vertex
// shaded + i becomes record bases[k] + i, and its triangles are renumbered to match), and each
// part's triangles binned into the tiles they touch. Returns how many triangles there are.
uint64_t joinAndBin(const SetupContext& c, Renderer::Scratch& s, unsigned parts) {
  const uint32_t stride = c.layout.clip.stride(), shaded = c.shaded;
  std::vector<uint32_t>& bases = s.chunkBases;
  bases.resize(parts);
  for (unsigned k = 0; k < parts; ++k) {
    bases[k] = uint32_t(s.records.size() / stride);
    s.records.insert(s.records.end(), s.chunks[k].extraRecords.begin(), s.chunks[k].extraRecords.end());
  }
  s.rasterizer->resetBins(parts);
  runChunks(s.pool.get(), parts, parts, 1, [&](unsigned k, size_t, size_t) {
    const uint32_t shift = bases[k] - shaded;
    if (shift != 0 && !s.chunks[k].extraRecords.empty())  // else no triangle names a clipped vertex, or it is in place
      for (SetupTriangle& t : s.chunks[k].triangles)
        for (uint32_t& v : t.vertex)
          if (v >= shaded) v += shift;
    s.rasterizer->binChunk(k, s.chunks[k].triangles);
  });
  uint64_t triangles = 0;
  for (unsigned k = 0; k < parts; ++k) triangles += s.chunks[k].triangles.size();
  return triangles;
}

// 4. Per tile: rasterization, early depth, the fragment stage, late depth, blending ----------

// Clears recorded on the framebuffer before the draw (Framebuffer defers them), carried out
// tile by tile by whichever worker shades the tile, just before it does.
struct TileClears {
  std::array<std::optional<glm::vec4>, kMaxColorTargets> color;
  std::optional<float> depth;
  bool any = false;

  void take(Framebuffer& fb) {
    for (uint32_t t = 0; t < fb.colorTargetCount() && t < kMaxColorTargets; ++t) {
      color[t] = fb.colorTarget(t).takePendingClear();
      any |= color[t].has_value();
    }
    if (fb.hasDepth()) depth = fb.depthBuffer().takePendingClear();
    any |= depth.has_value();
  }
  void apply(Framebuffer& fb, const Rasterizer& r, uint32_t tile) const {
    uint32_t x0, y0, x1, y1;
    r.tileRect(tile, x0, y0, x1, y1);
    for (uint32_t t = 0; t < fb.colorTargetCount() && t < kMaxColorTargets; ++t)
      if (color[t]) fb.colorTarget(t).clearRect(*color[t], x0, y0, x1, y1);
    if (depth) fb.depthBuffer().clearRect(*depth, x0, y0, x1, y1);
  }
};

struct FragmentContext {
  const DrawCall& call;
  const Rasterizer& rasterizer;
  const std::vector<float>& records;
  uint32_t stride;
  Framebuffer& framebuffer;
  bool earlyDepth;
  std::vector<uint32_t>* overdraw;
  const TileClears& clears;
  DrawCapture* pixelCapture;  // a debug run's fragment capture, usually null
};

// Rasterization and the fragment stage, tile by tile, on up to `threads` workers; adds the
// fragment counts to `result` and reports the failure of the lowest failing tile.
void shadeFragments(const DrawContext& d, DrawResult& result) {
  Renderer::Scratch& s = d.s;
  const Rasterizer& rasterizer = *s.rasterizer;  // binned by setUpAndBin
  const interp::Module& fs = *d.program.fragment;
  TileClears clears;
  clears.take(d.framebuffer);
  // Early depth when the shader cannot change the outcome: it writes no depth, discards nothing.
  // A fragment capture tests depth late, so depth-failed fragments are shaded (and can be
  // debugged) too: the same pixels, as early depth is only used where it cannot change them.
  DrawCapture* pixelCapture = d.capture && d.capture->stage() == DrawCapture::Stage::Fragment ? d.capture : nullptr;
  const bool earlyDepth = d.call.state.depth.testEnable && !fs.writesFragDepth && !fs.usesDiscard && !pixelCapture;
  const FragmentContext c{d.call, rasterizer, s.records, s.layout.clip.stride(), d.framebuffer, earlyDepth,
                          d.overdraw, clears, pixelCapture};
  const unsigned workers = std::min<unsigned>(d.threads, std::max(1u, rasterizer.tileCount()));
  prepareTileWorkers(d, workers);
  shadeTiles(c, s, workers);
  collectTileResults(s, workers, result);
}

// Each worker's fragment stage for this draw's program (reused while the program stays the
// same), its uniforms and images, and the colour targets it writes with plain stores.
void prepareTileWorkers(const DrawContext& d, unsigned workers) {
  Renderer::Scratch& s = d.s;
  if (s.fragmentModule != d.program.fragment.get()) {  // another shader: new stages
    s.tileWorkers.clear();
    s.fragmentModule = d.program.fragment.get();
  }
  if (s.tileWorkers.size() < workers) s.tileWorkers.resize(workers);
  const DrawCall& call = d.call;
  for (unsigned k = 0; k < workers; ++k) {
    TileWorker& w = s.tileWorkers[k];
    if (!w.stage) w.stage = std::make_unique<FragmentStage>(d.program.fragment, s.layout, d.program.link, call.state.raster);
    else w.stage->rebind(s.layout, d.program.link, call.state.raster);
    w.stage->batch().setInstructionBudget(d.budget);
    bindResources(w.stage->batch(), call.fragmentUniforms, call.fragmentImages);
    w.stats = {};
    w.failedTile = ~0u;
    w.error.clear();
    const FragmentStage& stage = *w.stage;
    w.targets = std::min<uint32_t>(stage.colorLocations(), d.framebuffer.colorTargetCount());
    w.plainOutputs.fill(nullptr);
    for (uint32_t t = 0; t < w.targets; ++t)
      if (stage.hasColorOutput(t) && takesPlainStores(call.state, d.framebuffer, t))
        w.plainOutputs[t] = stage.colorWords(t);
  }
}

// Tile t is worker (t mod workers)'s, the same every frame: its framebuffer lines are then
// still in the cache of the core that wrote them last frame. Moving them between cores each
// frame, as handing out tiles first come first served did, cost a third of the second
// thread's gain. A worker that finishes its own tiles takes others' from the back of the
// list, so uneven scenes stay balanced.
void shadeTiles(const FragmentContext& c, Renderer::Scratch& s, unsigned workers) {
  const uint32_t tiles = c.rasterizer.tileCount();
  if (s.tileTakenSize < tiles) {
    s.tileTaken = std::make_unique<std::atomic<uint8_t>[]>(tiles);
    s.tileTakenSize = tiles;
  }
  std::atomic<uint8_t>* taken = s.tileTaken.get();
  for (uint32_t t = 0; t < tiles; ++t) taken[t].store(0, std::memory_order_relaxed);
  std::atomic<bool> failed{false};
  auto work = [&](unsigned k) {
    // One denormal-flush scope for all of this worker's batches (setting the mode per batch
    // stalls): the quad arithmetic around the shader runs flushed too, as on a GPU.
    interp::FlushDenormals flush;
    TileWorker& w = s.tileWorkers[k];
    auto shade = [&](uint32_t tile) {
      if (taken[tile].exchange(1, std::memory_order_relaxed)) return;  // another worker has it
      shadeTile(c, w, tile);
      if (w.failedTile != ~0u) failed = true;
    };
    for (uint32_t tile = k; tile < tiles && !failed; tile += workers) shade(tile);
    for (uint32_t tile = tiles; tile-- > 0 && !failed;) shade(tile);
  };
  if (workers > 1 && s.pool) s.pool->run(workers, work);
  else
    for (unsigned k = 0; k < workers; ++k) work(k);
  // A failure stops the workers early: the tiles they did not reach still get their clears.
  if (c.clears.any)
    for (uint32_t tile = 0; tile < tiles; ++tile)
      if (!taken[tile].load(std::memory_order_relaxed)) c.clears.apply(c.framebuffer, c.rasterizer, tile);
}

// One tile: its clears, its quads in submission order, kQuadsPerBatch at a time.
void shadeTile(const FragmentContext& c, TileWorker& w, uint32_t tile) {
  if (c.clears.any) c.clears.apply(c.framebuffer, c.rasterizer, tile);
  w.quads.clear();
  c.rasterizer.rasterizeTile(tile, w.quads);
  OutputMerger merger(c.call.state, c.framebuffer);  // after the clears: it holds the storage
  for (size_t i = 0; i < w.quads.size(); i += interp::kQuadsPerBatch) {
    uint32_t count = static_cast<uint32_t>(std::min<size_t>(interp::kQuadsPerBatch, w.quads.size() - i));
    if (!shadeQuads(c, w, merger, w.quads.data() + i, count)) {
      w.failedTile = tile;
      return;
    }
  }
}

// Shades up to kQuadsPerBatch quads and merges their fragments in order.
bool shadeQuads(const FragmentContext& c, TileWorker& w, OutputMerger& merger, const Quad* quads, uint32_t count) {
  FragmentStage& stage = *w.stage;
  QuadBatch& b = w.batch;
  b.slots = 0;
  for (uint32_t i = 0; i < count; ++i) {
    const Quad& q = quads[i];
    const SetupTriangle& t = *q.triangle;
    const QuadCentres centres = quadCentres(q.x, q.y);
    const f32x4 z = quadDepth(t, quadOffsets(t, centres));
    // Early depth: the shader cannot change the outcome, so test (and write) before shading;
    // a rejected quad costs no more than its depth.
    uint32_t mask = c.earlyDepth ? merger.testDepthQuad(q.x, q.y, z, q.coverage) : q.coverage;
    if (mask) b.add(q, mask, centres, z);
  }
  if (!b.slots) return true;
  stage.load(b, c.records.data(), c.stride);
  const bool hooked = c.pixelCapture && noteCapturedFragments(c, w);
  interp::RunResult r = stage.run(b);
  if (hooked) {
    stage.batch().setDebugHook(nullptr);
    c.pixelCapture->detach(r);
  }
  if (!r.ok) {
    w.error = describeFailure(stage.module(), r, "fragment");
    return false;
  }
  mergeQuads(c, w, merger);
  if (c.pixelCapture) noteCapturedFates(c, w);
  return true;
}

// A debug run: the batch's fragments at the captured pixel join the capture's list in draw
// order; the one to debug gets the recorder as the batch's hook (true then).
bool noteCapturedFragments(const FragmentContext& c, TileWorker& w) {
  DrawCapture& capture = *c.pixelCapture;
  const QuadBatch& b = w.batch;
  bool hooked = false;
  for (uint32_t s = 0; s < b.slots; ++s) {
    w.captured[s] = -1;
    const Quad& q = *b.quad[s];
    std::optional<uint32_t> lane = capture.laneOfPixel(q.x, q.y, b.coverage[s]);
    if (!lane) continue;
    PixelFragment f;
    f.draw = capture.currentDraw();
    f.primitive = q.triangle->primitive;
    f.depth = b.z[s * kQuadLanes + *lane];
    QuadBarycentrics bary;
    evaluateQuad(*q.triangle, q.x, q.y, bary);
    alignas(16) float oneOverW[kQuadLanes];
    storeF32x4(oneOverW, bary.oneOverW);
    f.oneOverW = oneOverW[*lane];
    f.frontFacing = q.triangle->frontFacing;
    const uint32_t index = capture.addFragment(f);
    w.captured[s] = int32_t(index);
    w.capturedLane[s] = uint8_t(*lane);
    if (capture.wantsHook(index)) {
      w.stage->batch().setDebugHook(capture.attach(w.stage->modulePointer(), s * kQuadLanes + *lane, index));
      hooked = true;
    }
  }
  return hooked;
}

// After the merge: what became of each captured fragment, its colour, and the target's pixel.
void noteCapturedFates(const FragmentContext& c, TileWorker& w) {
  const FragmentStage& stage = *w.stage;
  const QuadBatch& b = w.batch;
  for (uint32_t s = 0; s < b.slots; ++s) {
    if (w.captured[s] < 0) continue;
    PixelFragment& f = c.pixelCapture->fragmentAt(uint32_t(w.captured[s]));
    const uint32_t lane = s * kQuadLanes + w.capturedLane[s];
    if (stage.writesDepth()) f.depth = stage.depth(lane);
    if (stage.hasColorOutput(0)) f.shaded = stage.color(0, lane);
    if (stage.discarded(lane)) f.fate = FragmentFate::Discarded;
    else if (!((w.merged[s] >> w.capturedLane[s]) & 1u)) f.fate = FragmentFate::DepthFailed;
    else f.fate = FragmentFate::Written;
    if (c.framebuffer.colorTargetCount() > 0)
      f.after = c.framebuffer.colorTarget(0).loadPixel(c.pixelCapture->x(), c.pixelCapture->y());
    w.captured[s] = -1;
  }
}

// The output merger on the batch just shaded, quad by quad in submission order: the counts,
// late depth (when early depth could not be done), then every colour target, by plain stores
// of packed RGBA8 pixels or by OutputMerger::writeColor (blending, write masks, float targets).
void mergeQuads(const FragmentContext& c, TileWorker& w, OutputMerger& merger) {
  const FragmentStage& stage = *w.stage;
  const QuadBatch& b = w.batch;
  const uint32_t targets = w.targets;
  for (uint32_t target = 0; target < targets; ++target)
    if (w.plainOutputs[target]) packRgba8(w.plainOutputs[target], w.packed[target].data());
  const interp::LaneMask discarded = stage.discardedLanes();
  for (uint32_t s = 0; s < b.slots; ++s) {
    const Quad& q = *b.quad[s];
    const uint32_t coverage = b.coverage[s];
    w.stats.fragmentsShaded += uint32_t(std::popcount(coverage));
    if (c.overdraw)
      for (uint32_t l = 0; l < kQuadLanes; ++l)
        if ((coverage >> l) & 1u) ++(*c.overdraw)[size_t(quadLaneY(q.y, l)) * c.framebuffer.width() + quadLaneX(q.x, l)];
    uint32_t live = coverage & ~(discarded >> (s * kQuadLanes)) & 0xFu;
    if (!c.earlyDepth) live = merger.testDepthQuad(q.x, q.y, stage.writesDepth() ? stage.depthQuad(s) : b.depth(s), live);
    if (c.pixelCapture) w.merged[s] = uint8_t(live);
    if (!live) continue;
    w.stats.fragmentsWritten += uint32_t(std::popcount(live));
    for (uint32_t target = 0; target < targets; ++target) {
      if (w.plainOutputs[target]) {
        merger.storeQuadRgba8(target, q.x, q.y, w.packed[target].data() + s * kQuadLanes, live);
      } else if (stage.hasColorOutput(target)) {
        for (uint32_t l = 0; l < kQuadLanes; ++l)
          if ((live >> l) & 1u)
            merger.writeColor(target, quadLaneX(q.x, l), quadLaneY(q.y, l), stage.color(target, s * kQuadLanes + l));
      }
    }
  }
}

// The workers' counts added up, and the failure of the lowest failing tile, so the message
// does not depend on thread timing.
void collectTileResults(const Renderer::Scratch& s, unsigned workers, DrawResult& result) {
  const TileWorker* first = nullptr;
  for (unsigned k = 0; k < workers; ++k) {
    const TileWorker& w = s.tileWorkers[k];
    result.stats.fragmentsShaded += w.stats.fragmentsShaded;
    result.stats.fragmentsWritten += w.stats.fragmentsWritten;
    if (w.failedTile != ~0u && (!first || w.failedTile < first->failedTile)) first = &w;
  }
  if (first) {
    result.ok = false;
    result.error = first->error;
  }
}

}  // namespace

}  // namespace pipette::pipeline
