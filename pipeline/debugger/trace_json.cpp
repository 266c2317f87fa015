// The --trace JSON (trace_json.hpp; schema in docs/debugging.md, "The trace"): the capture's
// selection and what the renderer wrote, then every step with the changes it made, the
// diagnoses and the line counts. Values are glsl_value.hpp's JSON.
#include "pipeline/debugger/trace_json.hpp"

#include <bit>
#include <fstream>

#include "interpreter/debug/diagnoses.hpp"
#include "pipeline/debugger/debug_session.hpp"

namespace pipette::debugger {

namespace dbg = pipette::interp::debug;
using nlohmann::json;

namespace {

json vec4Json(const glm::vec4& v) {
  const dbg::GlslType type = dbg::GlslType::vectorOf(interp::ScalarKind::Float, 4);
  std::vector<uint32_t> words;
  for (int c = 0; c < 4; ++c) words.push_back(std::bit_cast<uint32_t>(v[c]));
  return dbg::toJson(type, words);
}

json valuesJson(const std::vector<NamedValue>& values) {
  json out = json::object();
  for (const NamedValue& v : values) out[v.name] = dbg::toJson(v.value);
  return out;
}

const char* fateName(pipeline::FragmentFate fate) {
  switch (fate) {
    case pipeline::FragmentFate::Written: return "written";
    case pipeline::FragmentFate::DepthFailed: return "depthFailed";
    case pipeline::FragmentFate::Discarded: return "discarded";
  }
  return "written";
}

const char* kindName(dbg::StepKind kind) {
  switch (kind) {
    case dbg::StepKind::Statement: return "statement";
    case dbg::StepKind::Entry: return "entry";
    case dbg::StepKind::Return: return "return";
    case dbg::StepKind::Discard: return "discard";
    case dbg::StepKind::Demote: return "demote";
  }
  return "statement";
}

json fragmentsJson(const Capture& c) {
  json out = json::array();
  for (size_t i = 0; i < c.fragments.size(); ++i) {
    const pipeline::PixelFragment& f = c.fragments[i];
    out.push_back({{"index", i}, {"draw", f.draw}, {"primitive", f.primitive}, {"depth", f.depth},
                   {"fate", fateName(f.fate)}, {"final", f.final}, {"frontFacing", f.frontFacing},
                   {"color", vec4Json(f.shaded)}});
  }
  return out;
}

json writtenJson(const Capture& c) {
  switch (c.written.kind) {
    case Written::Kind::Discarded: return "discarded";
    case Written::Kind::DepthFailed: return "depthFailed";
    case Written::Kind::Color:
    case Written::Kind::Vertex: return vec4Json(c.written.color);
  }
  return nullptr;
}

json stepsJson(const Capture& c) {
  const dbg::LaneRecording& r = c.lane();
  json out = json::array();
  for (const dbg::Step& s : r.steps) {
    json changes = json::array();
    for (uint32_t k = s.firstChange; k < s.firstChange + s.changeCount; ++k) {
      const dbg::Change& ch = r.changes[k];
      const std::string name = r.debugInfo().variables[ch.variable].name + ch.path;
      changes.push_back({{"name", name}, {"type", ch.type->name},
                         {"before", ch.wasDefined ? dbg::toJson(r.changeBefore(ch)) : json(nullptr)},
                         {"after", dbg::toJson(r.changeAfter(ch))}});
    }
    json step = {{"file", c.fileOf(s.line)}, {"line", c.lineNumberOf(s.line)},
                 {"function", r.debugInfo().functions[s.function].name}, {"depth", s.depth},
                 {"kind", kindName(s.kind)}, {"changes", std::move(changes)}};
    if (std::optional<dbg::Value> v = r.returnValue(s)) step["returned"] = dbg::toJson(*v);
    out.push_back(std::move(step));
  }
  return out;
}

json diagnosesJson(const DebugSession& session) {
  auto strings = [](const std::vector<std::string>& v) { return json(v); };
  json counts = json::array();
  for (const dbg::LineCount& l : session.lineCounts())
    counts.push_back({{"file", l.file < session.capture().module().sourceFiles.size()
                                   ? session.capture().module().sourceFiles[l.file] : ""},
                      {"line", l.line}, {"count", l.count}});
  return {{"nanOrigins", strings(session.nanDiagnoses())},
          {"unsetReads", strings(session.unsetReadDiagnoses())},
          {"divergence", strings(session.divergenceDiagnoses())},
          {"lineCounts", std::move(counts)}};
}

}  // namespace

json traceJson(const Capture& capture) {
  json t;
  t["stage"] = capture.stage == Stage::Fragment ? "fragment" : "vertex";
  if (capture.stage == Stage::Fragment) {
    t["pixel"] = {capture.pixel.x, capture.pixel.y};
    t["size"] = {capture.width, capture.height};
    t["fragCoord"] = vec4Json(capture.fragCoord);
    t["fragments"] = fragmentsJson(capture);
    t["fragment"] = capture.chosenFragment;
  } else {
    t["vertex"] = capture.vertex;
  }
  t["draw"] = capture.draw;
  t["inputs"] = valuesJson(capture.inputs());
  t["uniforms"] = valuesJson(capture.uniforms());
  t["outputs"] = valuesJson(capture.outputs());
  t["written"] = writtenJson(capture);
  auto shared = std::shared_ptr<const Capture>(&capture, [](const Capture*) {});  // borrowed for the session
  DebugSession session(shared);
  t["outcome"] = session.outcome();
  t["steps"] = stepsJson(capture);
  json d = diagnosesJson(session);
  t["lineCounts"] = d["lineCounts"];
  d.erase("lineCounts");
  t["diagnoses"] = std::move(d);
  return t;
}

bool writeTrace(const Capture& capture, const std::string& path, std::string& error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    error = path + ": cannot write the trace (does the folder exist, and may you write there?)";
    return false;
  }
  out << traceJson(capture).dump(1) << "\n";
  if (!out) {
    error = path + ": writing the trace failed";
    return false;
  }
  return true;
}

}  // namespace pipette::debugger
