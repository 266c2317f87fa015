// Renderer::draw(): the pipeline in stage order. Each phase runs on the renderer's threads:
// vertices and primitives in contiguous parts joined in order, tiles handed out one at a time
// to workers with their own interpreter batches. Within a tile, quads are shaded and merged in
// submission order, four quads per batch, so the image is the same for any thread count.
#include "pipeline/renderer.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>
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
#include "pipeline/vertex_stage.hpp"

namespace pipette::pipeline {

// Set-up of one contiguous part of a draw's primitives. Vertices that clipping creates go to
// `extraRecords` first, numbered from the draw's vertex count on, and join the shared records
// (renumbered) once every part is done, so parts can be set up on separate threads.
struct alignas(64) SetupChunk {
  std::vector<SetupTriangle> triangles;
  std::vector<float> extraRecords;
  ClippedPolygon polygon;
  std::optional<Clipper> clipper;
};

// One worker's share of the fragment work: its own batch, quads and counters. Aligned to
// cache lines, so that one worker updating its counters never invalidates the line another
// worker reads its stage pointer from (false sharing cost more than a second thread gained).
struct alignas(64) TileWorker {
  std::unique_ptr<FragmentStage> stage;
  QuadList quads;
  DrawStats stats;
  uint32_t failedTile = ~0u;
  std::string error;
  // Fixed for the draw: the colour targets written, and for each one that takes plain stores
  // (RGBA8, no blending, every channel written) the shader output to convert straight from.
  uint32_t targets = 0;
  std::array<const float*, kMaxColorTargets> plainOutputs{};
  // Per tile: the RGBA8 bytes of each plain target, fetched once it is cleared.
  std::array<uint8_t*, kMaxColorTargets> plainPixels{};
  // Per batch: the quads being shaded, and each plain target's pixels packed from them.
  QuadBatch batch;
  alignas(64) std::array<std::array<uint32_t, interp::kLanes>, kMaxColorTargets> packed{};
};

// Everything a draw needs beyond its inputs, kept from draw to draw so that a steady stream
// of draws allocates nothing: arrays keep their capacity, and the shader stages (with their
// interpreter batches) are reused while the program stays the same.
struct Renderer::Scratch {
  std::unique_ptr<WorkerPool> pool;  // started by the first draw that has use for it
  std::vector<VertexAttribute> attributes;
  std::vector<std::unique_ptr<VertexStage>> vertexStages;  // one per vertex part
  const interp::Module* vertexModule = nullptr;             // whose vertexStages are
  std::vector<interp::RunResult> vertexResults;
  VertexOutputLayout layout;
  std::vector<float> records;
  std::vector<uint32_t> vertexIds;
  std::vector<AssembledPrimitive> primitives;
  std::vector<SetupChunk> chunks;
  std::vector<uint32_t> chunkBases;
  std::vector<WindowVertex> windowVertices;  // setupAndBin: per record, computed once
  std::vector<uint32_t> outcodes;
  std::optional<Rasterizer> rasterizer;
  std::vector<TileWorker> tileWorkers;
  // shadeFragments: per tile, whether a worker has taken it (and so done its deferred clears).
  std::unique_ptr<std::atomic<uint8_t>[]> tileTaken;
  size_t tileTakenSize = 0;
  const interp::Module* fragmentModule = nullptr;  // whose tileWorkers' stages are
};

namespace {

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

bool writesClipDistance(const frontend::CompiledShader& vs) {
  for (const frontend::StageVariable& v : vs.reflection.outputs)
    if (v.builtIn == "ClipDistance" && v.used) return true;
  return false;
}

// Streams bound to vertex shader inputs: by name when the input exists, else by location.
// Fills `out` in place, so its arrays keep their capacity from the previous draw.
void fetchAttributes(const DrawCall& call, const interp::Module& vs, std::vector<VertexAttribute>& out) {
  size_t n = 0;
  for (const AttributeStream& s : call.attributes) {
    int32_t location = s.location;
    if (!s.name.empty())
      if (const interp::InterfaceVariable* in = vs.findInput(s.name)) location = in->location;
    if (location < 0) continue;
    if (out.size() <= n) out.emplace_back();
    VertexAttribute& a = out[n++];
    a.location = location;
    a.components = s.components;
    a.divisor = s.divisor;
    if (s.integer) a.words.assign(s.ints.begin(), s.ints.end());
    else a.setFloats(s.floats);
  }
  out.resize(n);
}

struct SetupContext {
  const DrawCall& call;
  const VertexOutputLayout& layout;
  ScissorRect scissor;
  const std::vector<float>& records;  // the vertex stage's records (clipped vertices not yet among them)
  uint32_t shaded;                    // how many records that is
  // Per record, computed once by setupAndBin (a vertex is shared by about six triangles): its
  // window position and its clipper outsideMask.
  const WindowVertex* windows = nullptr;
  const uint32_t* outcodes = nullptr;
};

// Vertex v's record: the vertex stage's, or one of this chunk's clipped vertices.
const float* recordOf(const SetupContext& c, const SetupChunk& chunk, uint32_t v) {
  const uint32_t stride = c.layout.clip.stride();
  return v < c.shaded ? c.records.data() + size_t(v) * stride
                      : chunk.extraRecords.data() + size_t(v - c.shaded) * stride;
}

void setupTriangleFrom(const SetupContext& c, SetupChunk& chunk, std::array<uint32_t, 3> v, uint32_t provoking) {
  std::array<WindowVertex, 3> w;
  for (int i = 0; i < 3; ++i)
    w[i] = v[i] < c.shaded ? c.windows[v[i]]
                           : toWindow(recordOf(c, chunk, v[i]), c.call.state.viewport, c.call.state.depthRange);
  // Set up in place at the end of the list, dropped again when there is nothing to draw.
  if (!setupTriangleInto(w, v, provoking, c.call.state.raster, c.scissor, chunk.triangles.emplace_back()))
    chunk.triangles.pop_back();
}

// Clipping and set-up of primitives [begin, end). Clipped polygons append their new vertices
// to the chunk's records and are fanned from their first vertex; flat varyings keep the
// original provoking vertex.
void setupPrimitives(const SetupContext& c, std::span<const AssembledPrimitive> primitives, SetupChunk& chunk) {
  const uint32_t stride = c.layout.clip.stride();
  const RasterState& raster = c.call.state.raster;
  Clipper& clipper = *chunk.clipper;  // reset by setupAndBin
  auto record = [&](uint32_t v) { return recordOf(c, chunk, v); };
  auto appendPolygon = [&]() {
    uint32_t base = c.shaded + static_cast<uint32_t>(chunk.extraRecords.size() / stride);
    chunk.extraRecords.insert(chunk.extraRecords.end(), chunk.polygon.data.begin(),
                              chunk.polygon.data.begin() + size_t(chunk.polygon.count) * stride);
    return base;
  };
  chunk.triangles.clear();
  chunk.extraRecords.clear();
  for (const AssembledPrimitive& p : primitives) {
    if (p.vertexCount == 3) {
      ClipOutcome o = clipper.clipTriangle(record(p.vertex[0]), record(p.vertex[1]), record(p.vertex[2]),
                                           c.outcodes[p.vertex[0]], c.outcodes[p.vertex[1]], c.outcodes[p.vertex[2]],
                                           chunk.polygon);
      if (o == ClipOutcome::Inside) setupTriangleFrom(c, chunk, p.vertex, p.provoking);
      if (o != ClipOutcome::Clipped) continue;
      uint32_t base = appendPolygon();
      for (uint32_t i = 1; i + 1 < chunk.polygon.count; ++i)
        setupTriangleFrom(c, chunk, {base, base + i, base + i + 1}, p.provoking);
    } else if (p.vertexCount == 2) {
      std::array<uint32_t, 2> v = {p.vertex[0], p.vertex[1]};
      ClipOutcome o = clipper.clipLine(record(v[0]), record(v[1]), chunk.polygon);
      if (o == ClipOutcome::Culled) continue;
      if (o == ClipOutcome::Clipped) {
        uint32_t base = appendPolygon();
        v = {base, base + 1};
      }
      WindowVertex a = toWindow(record(v[0]), c.call.state.viewport, c.call.state.depthRange);
      WindowVertex b = toWindow(record(v[1]), c.call.state.viewport, c.call.state.depthRange);
      std::array<SetupTriangle, 2> parts;
      uint32_t n = setupLine(a, b, raster.lineWidth, v[0], v[1], p.provoking, c.scissor, parts);
      chunk.triangles.insert(chunk.triangles.end(), parts.begin(), parts.begin() + n);
    } else {
      if (!clipper.isPointVisible(record(p.vertex[0]))) continue;
      float size = raster.pointSize;
      if (raster.programPointSize && c.layout.pointSizeOffset >= 0) size = record(p.vertex[0])[c.layout.pointSizeOffset];
      WindowVertex center = toWindow(record(p.vertex[0]), c.call.state.viewport, c.call.state.depthRange);
      std::array<SetupTriangle, 2> parts;
      uint32_t n = setupPoint(center, std::max(size, 1.0f), p.vertex[0], c.scissor, parts);
      chunk.triangles.insert(chunk.triangles.end(), parts.begin(), parts.begin() + n);
    }
  }
}

// Set-up of every primitive in `chunks` parts on as many threads, then the clipped vertices
// appended to the records in part order and the parts binned (in parallel again). Triangles
// and records come out as a single thread would make them.
uint64_t setupAndBin(const SetupContext& context, Renderer::Scratch& s, unsigned threads) {
  const uint32_t stride = context.layout.clip.stride();
  const unsigned chunks = chunkCount(threads, s.primitives.size(), kMinimumPart);
  const unsigned vertexChunks = chunkCount(threads, context.shaded, kMinimumPart);
  if (s.chunks.size() < std::max(chunks, vertexChunks)) s.chunks.resize(std::max(chunks, vertexChunks));
  const RasterState& raster = context.call.state.raster;
  for (unsigned k = 0; k < std::max(chunks, vertexChunks); ++k) {
    SetupChunk& chunk = s.chunks[k];
    if (chunk.clipper) chunk.clipper->reset(context.layout.clip, raster.clipDistancesEnabled);
    else chunk.clipper.emplace(context.layout.clip, raster.clipDistancesEnabled);
  }
  // Each vertex's window position and clip codes, once rather than once per triangle using it.
  s.windowVertices.resize(context.shaded);
  s.outcodes.resize(context.shaded);
  runChunks(s.pool.get(), context.shaded, vertexChunks, 1, [&](unsigned k, size_t begin, size_t end) {
    const Clipper& clipper = *s.chunks[k].clipper;
    for (size_t v = begin; v < end; ++v) {
      const float* record = context.records.data() + v * stride;
      s.outcodes[v] = clipper.outsideMask(record);
      s.windowVertices[v] = toWindow(record, context.call.state.viewport, context.call.state.depthRange);
    }
  });
  SetupContext c = context;
  c.windows = s.windowVertices.data();
  c.outcodes = s.outcodes.data();
  runChunks(s.pool.get(), s.primitives.size(), chunks, 1, [&](unsigned k, size_t begin, size_t end) {
    setupPrimitives(c, std::span(s.primitives).subspan(begin, end - begin), s.chunks[k]);
  });
  // Chunk k's clipped vertex shaded + i becomes record bases[k] + i.
  const uint32_t shaded = c.shaded;
  std::vector<uint32_t>& bases = s.chunkBases;
  bases.resize(chunks);
  for (unsigned k = 0; k < chunks; ++k) {
    bases[k] = uint32_t(s.records.size() / stride);
    s.records.insert(s.records.end(), s.chunks[k].extraRecords.begin(), s.chunks[k].extraRecords.end());
  }
  s.rasterizer->resetBins(chunks);
  runChunks(s.pool.get(), chunks, chunks, 1, [&](unsigned k, size_t, size_t) {
    const uint32_t shift = bases[k] - shaded;
    if (shift != 0 && !s.chunks[k].extraRecords.empty())  // else no triangle names a clipped vertex, or it is in place
      for (SetupTriangle& t : s.chunks[k].triangles)
        for (uint32_t& v : t.vertex)
          if (v >= shaded) v += shift;
    s.rasterizer->binChunk(k, s.chunks[k].triangles);
  });
  uint64_t triangles = 0;
  for (unsigned k = 0; k < chunks; ++k) triangles += s.chunks[k].triangles.size();
  return triangles;
}

// Vertex stage: vertices 0 .. shadeCount-1 of every instance, in parts of whole batches on up
// to `threads` threads, each with its own stage. Reports the failure of the lowest part.
interp::RunResult shadeVertices(const DrawCall& call, uint32_t shadeCount, uint32_t instances, unsigned threads,
                                uint64_t budget, Renderer::Scratch& s) {
  const ShaderProgram& program = *call.program;
  fetchAttributes(call, *program.vertex, s.attributes);
  const unsigned chunks = chunkCount(threads, shadeCount, kMinimumPart);
  if (s.vertexModule != program.vertex.get()) {  // another shader: new stages
    s.vertexStages.clear();
    s.vertexModule = program.vertex.get();
  }
  while (s.vertexStages.size() < chunks) s.vertexStages.push_back(std::make_unique<VertexStage>(program.vertex));
  for (unsigned k = 0; k < chunks; ++k) {
    s.vertexStages[k]->batch().setInstructionBudget(budget);
    bindResources(s.vertexStages[k]->batch(), call.vertexUniforms, call.vertexImages);
  }
  s.vertexResults.resize(chunks);
  s.layout = s.vertexStages[0]->layout();
  // A vertex whose shader never writes gl_Position is at the clip-space origin, w = 0: the
  // clipper's w guard then drops it.
  s.records.assign(size_t(shadeCount) * instances * s.layout.clip.stride(), 0.0f);
  runChunks(s.pool.get(), shadeCount, chunks, interp::kLanes, [&](unsigned k, size_t begin, size_t end) {
    interp::FlushDenormals flush;  // once for the part's batches, not per batch
    s.vertexResults[k] = s.vertexStages[k]->shadeRange(s.attributes, shadeCount, instances, uint32_t(begin),
                                                       uint32_t(end), s.records.data());
  });
  for (const interp::RunResult& r : s.vertexResults)
    if (!r.ok) return r;
  return {};
}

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
};

// RGBA8 pixels of every lane of a float vec4 output stored [component][lane], as
// little-endian words whose bytes are R, G, B, A (toUnorm8 per channel), on wide vectors.
void packRgba8(const float* output, uint32_t* packed) {
  static_assert(std::endian::native == std::endian::little, "RGBA8 words are stored as bytes R, G, B, A");
  for (size_t lane = 0; lane < interp::kLanes; lane += laneCount<f32xWide>) {
    u32xWide pixels{};
    for (uint32_t ch = 0; ch < 4; ++ch) {
      const f32xWide v = loadAs<f32xWide>(output + ch * interp::kLanes + lane);
      pixels |= u32xWide(toUnorm8Lanes<f32xWide, i32xWide>(v)) << (8u * ch);
    }
    storeAs(packed + lane, pixels);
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
  interp::RunResult r = stage.run(b);
  if (!r.ok) {
    w.error = describeFailure(stage.module(), r, "fragment");
    return false;
  }
  const uint32_t targets = w.targets;
  const std::array<const float*, kMaxColorTargets>& plain = w.plainOutputs;
  for (uint32_t target = 0; target < targets; ++target)
    if (plain[target]) packRgba8(plain[target], w.packed[target].data());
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
    if (!live) continue;
    w.stats.fragmentsWritten += uint32_t(std::popcount(live));
    for (uint32_t target = 0; target < targets; ++target) {
      if (plain[target]) {
        const uint32_t* pixels = w.packed[target].data() + s * kQuadLanes;
        const uint32_t width = c.framebuffer.width();
        if (uint32_t(q.x) + 1 < width && uint32_t(q.y) + 1 < c.framebuffer.height()) {
          // Two rows of two adjacent pixels, the live lanes blended over what is there: no
          // branch on the coverage, which edge quads would mispredict.
          uint8_t* row0 = w.plainPixels[target] + (size_t(q.y) * width + uint32_t(q.x)) * 4;
          uint8_t* row1 = row0 + size_t(width) * 4;
          u32x4 fresh;
          std::memcpy(&fresh, pixels, sizeof fresh);
          const i32x4 keep = (i32x4{1, 2, 4, 8} & int32_t(live)) != 0;
          storeQuadRows(row0, row1, keep ? fresh : loadQuadRows(row0, row1));
        } else {  // the quad hangs over the top or right edge
          ColorTarget& ct = c.framebuffer.colorTarget(target);
          for (uint32_t l = 0; l < kQuadLanes; ++l)
            if ((live >> l) & 1u) std::memcpy(ct.rgba8At(quadLaneX(q.x, l), quadLaneY(q.y, l)), pixels + l, 4);
        }
      } else if (stage.hasColorOutput(target)) {
        for (uint32_t l = 0; l < kQuadLanes; ++l)
          if ((live >> l) & 1u)
            merger.writeColor(target, quadLaneX(q.x, l), quadLaneY(q.y, l), stage.color(target, s * kQuadLanes + l));
      }
    }
  }
  return true;
}

void shadeTile(const FragmentContext& c, TileWorker& w, uint32_t tile) {
  if (c.clears.any) c.clears.apply(c.framebuffer, c.rasterizer, tile);
  for (uint32_t t = 0; t < w.targets; ++t)
    if (w.plainOutputs[t]) w.plainPixels[t] = c.framebuffer.colorTarget(t).rgba8At(0, 0);
  w.quads.clear();
  c.rasterizer.rasterizeTile(tile, w.quads);
  OutputMerger merger(c.call.state, c.framebuffer);
  for (size_t i = 0; i < w.quads.size(); i += interp::kQuadsPerBatch) {
    uint32_t count = static_cast<uint32_t>(std::min<size_t>(interp::kQuadsPerBatch, w.quads.size() - i));
    if (!shadeQuads(c, w, merger, w.quads.data() + i, count)) {
      w.failedTile = tile;
      return;
    }
  }
}

struct FragmentInputs {
  const DrawCall& call;
  const ShaderProgram& program;
  const VertexOutputLayout& layout;
  Renderer::Scratch& scratch;
  Framebuffer& framebuffer;
  unsigned threads;
  uint64_t budget;
  std::vector<uint32_t>* overdraw;
};

// Rasterization and the fragment stage, tile by tile, on `threads` workers; adds the
// fragment counts to `result` and reports the failure of the lowest failing tile.
void shadeFragments(const FragmentInputs& in, DrawResult& result) {
  const DrawCall& call = in.call;
  const Rasterizer& rasterizer = *in.scratch.rasterizer;  // binned by setupAndBin
  const interp::Module& fs = *in.program.fragment;
  TileClears clears;
  clears.take(in.framebuffer);
  FragmentContext fc{call, rasterizer, in.scratch.records, in.layout.clip.stride(), in.framebuffer,
                     call.state.depth.testEnable && !fs.writesFragDepth && !fs.usesDiscard, in.overdraw,
                     clears};
  const unsigned workers = std::min<unsigned>(in.threads, std::max(1u, rasterizer.tileCount()));
  Renderer::Scratch& s = in.scratch;
  if (s.fragmentModule != in.program.fragment.get()) {  // another shader: new stages
    s.tileWorkers.clear();
    s.fragmentModule = in.program.fragment.get();
  }
  if (s.tileWorkers.size() < workers) s.tileWorkers.resize(workers);
  for (unsigned k = 0; k < workers; ++k) {
    TileWorker& w = s.tileWorkers[k];
    if (!w.stage) w.stage = std::make_unique<FragmentStage>(in.program.fragment, in.layout, in.program.link, call.state.raster);
    else w.stage->rebind(in.layout, in.program.link, call.state.raster);
    w.stage->batch().setInstructionBudget(in.budget);
    bindResources(w.stage->batch(), call.fragmentUniforms, call.fragmentImages);
    w.stats = {};
    w.failedTile = ~0u;
    w.error.clear();
    const FragmentStage& stage = *w.stage;
    w.targets = std::min<uint32_t>(stage.colorLocations(), in.framebuffer.colorTargetCount());
    w.plainOutputs.fill(nullptr);
    for (uint32_t t = 0; t < w.targets; ++t) {
      const ColorTargetState& ts = call.state.targets[t];
      if (stage.hasColorOutput(t) && !ts.blend.enable && ts.writeMask == kColorWriteAll &&
          in.framebuffer.colorTarget(t).isUnorm())
        w.plainOutputs[t] = stage.colorFloats(t);
    }
  }
  std::vector<TileWorker>& tileWorkers = s.tileWorkers;
  // Tile t is worker (t mod workers)'s, the same every frame: its framebuffer lines are then
  // still in the cache of the core that wrote them last frame. Moving them between cores
  // each frame, as handing out tiles first come first served did, cost a third of the
  // second thread's gain. A worker that finishes its own tiles takes others' from the back
  // of the list, so uneven scenes stay balanced.
  const uint32_t tiles = rasterizer.tileCount();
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
    TileWorker& w = tileWorkers[k];
    auto shade = [&](uint32_t tile) {
      if (taken[tile].exchange(1, std::memory_order_relaxed)) return;  // another worker has it
      shadeTile(fc, w, tile);
      if (w.failedTile != ~0u) failed = true;
    };
    for (uint32_t tile = k; tile < tiles && !failed; tile += workers) shade(tile);
    for (uint32_t tile = tiles; tile-- > 0 && !failed;) shade(tile);
  };
  if (workers > 1 && s.pool) s.pool->run(workers, work);
  else
    for (unsigned k = 0; k < workers; ++k) work(k);
  // A failure stops the workers early: the tiles they did not reach still get their clears.
  if (clears.any)
    for (uint32_t tile = 0; tile < tiles; ++tile)
      if (!taken[tile].load(std::memory_order_relaxed)) clears.apply(in.framebuffer, rasterizer, tile);
  // Report the failure of the lowest tile, so the message does not depend on thread timing.
  const TileWorker* first = nullptr;
  for (unsigned k = 0; k < workers; ++k) {
    const TileWorker& w = tileWorkers[k];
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

Renderer::Renderer(unsigned threads) : threads_(std::max(1u, threads)), scratch_(std::make_unique<Scratch>()) {}
Renderer::~Renderer() = default;

DrawResult Renderer::draw(const DrawCall& call, Framebuffer& framebuffer) {
  DrawResult result;
  if (!call.program || !call.program->vertex || !call.program->fragment) {
    result.ok = false;
    result.error = "draw call without a linked program";
    return result;
  }
  if (call.instanceCount == 0) return result;  // GL draws nothing
  const ShaderProgram& program = *call.program;
  Scratch& s = *scratch_;
  // Vertex stage: shade every vertex the draw can reference, once.
  s.vertexIds.clear();
  uint32_t shadeCount = 0;
  if (call.indices.empty()) {
    for (uint32_t i = 0; i < call.vertexCount; ++i) s.vertexIds.push_back(call.firstVertex + i);
    shadeCount = call.firstVertex + call.vertexCount;
  } else {
    size_t n = call.vertexCount ? std::min<size_t>(call.vertexCount, call.indices.size()) : call.indices.size();
    s.vertexIds.assign(call.indices.begin(), call.indices.begin() + n);
    for (uint32_t i : s.vertexIds) shadeCount = std::max(shadeCount, i + 1);
  }
  // Instances: vertex v of instance i is record i * shadeCount + v.
  const uint32_t instances = call.instanceCount;
  if (threads_ > 1 && !s.pool) s.pool = std::make_unique<WorkerPool>(threads_);
  interp::RunResult vr = shadeVertices(call, shadeCount, instances, threads_, budget_, s);
  VertexOutputLayout& layout = s.layout;
  if (!vr.ok) {
    result.ok = false;
    result.error = describeFailure(*program.vertex, vr, "vertex");
    return result;
  }
  const uint32_t baseCount = shadeCount;
  shadeCount *= instances;  // every record from here on
  result.stats.verticesShaded = shadeCount;
  // Legacy user clip planes read gl_ClipVertex into clip distances (clip_vertex.hpp).
  applyClipVertex(call.clipPlanes, call.state.raster.clipDistancesEnabled, writesClipDistance(program.vertexShader),
                  shadeCount, layout, s.records);
  clampVertexColors(layout, shadeCount, s.records);  // GL_CLAMP_VERTEX_COLOR (vertex_color_clamp.hpp)
  // Primitive assembly, clipping, set-up.
  // Primitive assembly restarts with each instance (a strip does not join the next one).
  s.primitives.clear();
  assemblePrimitives(call.state.topology, call.state.raster.provokingVertex, s.vertexIds, s.primitives);
  for (uint32_t i = 1; i < instances; ++i) {
    std::vector<uint32_t> ids(s.vertexIds);
    for (uint32_t& id : ids) id += i * baseCount;
    assemblePrimitives(call.state.topology, call.state.raster.provokingVertex, ids, s.primitives);
  }
  result.stats.primitivesAssembled = s.primitives.size();
  SetupContext setup{call, layout, makeScissor(framebuffer.width(), framebuffer.height(), call.state.viewport),
                     s.records, uint32_t(s.records.size() / layout.clip.stride())};
  if (!s.rasterizer || s.rasterizer->width() != framebuffer.width() || s.rasterizer->height() != framebuffer.height())
    s.rasterizer.emplace(framebuffer.width(), framebuffer.height());
  NoPerspectiveClipping noPerspective(layout, program.vertexShader.reflection);
  noPerspective.premultiply(s.records, shadeCount);
  result.stats.trianglesRasterized = setupAndBin(setup, s, threads_);
  noPerspective.restore(s.records, shadeCount);
  // Rasterization and the fragment stage, tile by tile.
  shadeFragments({call, program, layout, s, framebuffer, threads_, budget_, overdraw_}, result);
  return result;
}

}  // namespace pipette::pipeline
