// The look-up requests of a launched session (see debug_requests.hpp): threads, stack frames,
// scopes, variables, evaluate and breakpoints. The motions and what they report are in
// stop_reports.cpp.
#include "pipeline/dap/debug_requests.hpp"

#include <cmath>
#include <filesystem>

#include "frontend/closest_name.hpp"
#include "interpreter/debug/glsl_value.hpp"

namespace pipette::dap {

namespace dbg = pipette::debugger;
using nlohmann::json;

namespace {

constexpr int64_t kLevelsPerLane = 1 << 16;

const char* scopeName(dbg::ScopeKind kind) {
  switch (kind) {
    case dbg::ScopeKind::Locals: return "Locals";
    case dbg::ScopeKind::Inputs: return "Inputs";
    case dbg::ScopeKind::Uniforms: return "Uniforms";
    case dbg::ScopeKind::Outputs: return "Outputs";
  }
  return "";
}

}  // namespace

int64_t frameIdOf(uint32_t lane, uint32_t level) { return int64_t(lane) * kLevelsPerLane + level + 1; }

bool splitFrameId(int64_t id, uint32_t& lane, uint32_t& level) {
  if (id < 1 || id > 4 * kLevelsPerLane) return false;
  lane = uint32_t((id - 1) / kLevelsPerLane);
  level = uint32_t((id - 1) % kLevelsPerLane);
  return true;
}

DebugRequests::DebugRequests(Channel& channel, std::shared_ptr<const dbg::Capture> capture, bool stopOnEntry)
    : channel_(channel), capture_(capture), session_(capture), stopOnEntry_(stopOnEntry) {}

void DebugRequests::handle(const std::string& command, const json& request, const json& arguments) {
  if (command == "threads") return threads(request);
  if (command == "stackTrace") return stackTrace(request, arguments);
  if (command == "scopes") return scopes(request, arguments);
  if (command == "variables") return variables(request, arguments);
  if (command == "evaluate") return evaluate(request, arguments);
  if (command == "setBreakpoints") return setBreakpoints(request, arguments);
  if (command == "next" || command == "stepIn" || command == "stepOut" || command == "continue" ||
      command == "stepBack" || command == "reverseContinue" || command == "pause")
    return move(command, request, arguments);
  throw RequestError("pipette dap does not support the '" + command + "' request");
}

const dbg::DebugSession& DebugRequests::viewOf(uint32_t lane) {
  if (lane == session_.lane()) return session_;
  auto it = otherLanes_.find(lane);
  if (it == otherLanes_.end()) {
    dbg::DebugSession view = session_;
    std::string error;
    if (!view.selectLane(lane, &error)) throw RequestError("lane " + std::to_string(lane) + ": " + error);
    it = otherLanes_.emplace(lane, std::move(view)).first;
  }
  return it->second;
}

uint32_t DebugRequests::laneOfThread(const json& arguments, const char* field) const {
  int64_t thread = requireInteger(arguments, field);
  if (thread < 1 || thread > int64_t(session_.laneCount()))
    throw RequestError("there is no thread " + std::to_string(thread) + " (threads are the quad's lanes, 1 to " +
                       std::to_string(session_.laneCount()) + ")");
  return uint32_t(thread - 1);
}

// "lane 0 (x 12, y 7)", marked when it is the one debugged, a helper or discarded.
std::string DebugRequests::threadName(const dbg::QuadLaneInfo& lane) const {
  if (capture_->stage == dbg::Stage::Vertex) return "vertex " + std::to_string(capture_->vertex);
  // gl_FragCoord is at pixel centres, y up; the PNG counts y down from the top.
  long x = std::lround(lane.fragCoord.x - 0.5f), y = long(capture_->height) - 1 - std::lround(lane.fragCoord.y - 0.5f);
  std::string name = "lane " + std::to_string(lane.index) + " (pixel " + std::to_string(x) + ", " + std::to_string(y) + ")";
  if (lane.index == capture_->recording.chosen) name += " [the pixel asked for]";
  if (lane.helper) name += " [helper]";
  if (lane.notRun) name += " [not run]";
  else if (lane.discarded) name += " [discarded]";
  return name;
}

void DebugRequests::threads(const json& request) {
  json threads = json::array();
  for (const dbg::QuadLaneInfo& lane : session_.quad()) threads.push_back({{"id", lane.index + 1}, {"name", threadName(lane)}});
  if (threads.empty()) threads.push_back({{"id", 1}, {"name", threadName({})}});
  channel_.respond(request, {{"threads", threads}});
}

std::string DebugRequests::absolutePath(const std::string& path) const {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

void DebugRequests::stackTrace(const json& request, const json& arguments) {
  uint32_t lane = laneOfThread(arguments);
  const dbg::DebugSession& view = viewOf(lane);
  json frames = json::array();
  if (!view.atEnd()) {
    for (const dbg::FrameInfo& f : view.backtrace()) {
      json frame = {{"id", frameIdOf(lane, f.level)}, {"name", f.function}, {"line", f.line}, {"column", 1}};
      if (!f.path.empty()) frame["source"] = {{"name", std::filesystem::path(f.path).filename().string()}, {"path", absolutePath(f.path)}};
      frames.push_back(frame);
    }
  }
  size_t start = arguments.contains("startFrame") && arguments["startFrame"].is_number_unsigned() ? arguments["startFrame"].get<size_t>() : 0;
  size_t levels = arguments.contains("levels") && arguments["levels"].is_number_unsigned() ? arguments["levels"].get<size_t>() : 0;
  json page = json::array();
  for (size_t i = start; i < frames.size() && (levels == 0 || i < start + levels); ++i) page.push_back(frames[i]);
  channel_.respond(request, {{"stackFrames", page}, {"totalFrames", frames.size()}});
}

void DebugRequests::scopes(const json& request, const json& arguments) {
  uint32_t lane = 0, level = 0;
  if (!splitFrameId(requireInteger(arguments, "frameId"), lane, level) || lane >= session_.laneCount())
    throw RequestError("there is no stack frame " + arguments["frameId"].dump());
  json scopes = json::array();
  for (dbg::ScopeKind kind : {dbg::ScopeKind::Locals, dbg::ScopeKind::Inputs, dbg::ScopeKind::Uniforms, dbg::ScopeKind::Outputs}) {
    json scope = {{"name", scopeName(kind)}, {"variablesReference", handles_.add(ScopeHandle{lane, level, kind})},
                  {"expensive", false}};
    if (kind == dbg::ScopeKind::Locals) scope["presentationHint"] = "locals";
    scopes.push_back(scope);
  }
  channel_.respond(request, {{"scopes", scopes}});
}

void DebugRequests::variables(const json& request, const json& arguments) {
  const VariableHandles::Entry* entry = handles_.find(requireInteger(arguments, "variablesReference"));
  if (!entry) throw RequestError("that variables reference is no longer valid (the debugger has moved since)");
  json list = json::array();
  if (const auto* value = std::get_if<ValueHandle>(entry)) {
    ValueHandle copy = *value;  // children() adds handles, which may move the entry
    list = handles_.children(copy);
  } else {
    const ScopeHandle scope = std::get<ScopeHandle>(*entry);
    for (const dbg::NamedValue& v : viewOf(scope.lane).scope(scope.kind, scope.frame)) {
      json variable = handles_.variable(v.name, v.value, v.name);
      if (!v.defined) variable["value"] = "(not written yet) " + variable["value"].get<std::string>();
      list.push_back(variable);
    }
  }
  channel_.respond(request, {{"variables", list}});
}

void DebugRequests::evaluate(const json& request, const json& arguments) {
  std::string expression = requireField(arguments, "expression", json::value_t::string, "a string").get<std::string>();
  uint32_t lane = session_.lane(), level = 0;
  if (arguments.contains("frameId") && !splitFrameId(requireInteger(arguments, "frameId"), lane, level))
    throw RequestError("there is no stack frame " + arguments["frameId"].dump());
  const dbg::DebugSession& view = viewOf(lane);
  if (view.atEnd()) throw RequestError("the run has ended; step back to look at values");
  interp::debug::Evaluation result = view.evaluate(expression, level);
  if (!result.ok) throw RequestError(result.error);
  json variable = handles_.variable(expression, result.value, expression);
  json body = {{"result", variable["value"]}, {"type", variable["type"]}, {"variablesReference", variable["variablesReference"]}};
  for (const char* count : {"namedVariables", "indexedVariables"})
    if (variable.contains(count)) body[count] = variable[count];
  channel_.respond(request, body);
}

void DebugRequests::setBreakpoints(const json& request, const json& arguments) {
  const json& source = requireField(arguments, "source", json::value_t::object, "a Source object");
  std::string path = source.contains("path") && source["path"].is_string() ? source["path"].get<std::string>() : "";
  if (path.empty()) throw RequestError("setBreakpoints: the source has no path (pipette debugs files on disk)");
  std::vector<uint32_t>& ids = breakpointsOfSource_[absolutePath(path)];
  for (uint32_t id : ids) session_.deleteBreakpoint(id);
  ids.clear();
  otherLanes_.clear();
  json out = json::array();
  const json none = json::array();
  const json& wanted = arguments.contains("breakpoints") && arguments["breakpoints"].is_array() ? arguments["breakpoints"] : none;
  for (const json& b : wanted) {
    int64_t line = requireInteger(b, "line");
    std::string condition = b.contains("condition") && b["condition"].is_string() ? b["condition"].get<std::string>() : "";
    dbg::Breakpoint bp = session_.addBreakpoint(path + ":" + std::to_string(std::max<int64_t>(line, 0)), condition);
    ids.push_back(bp.id);
    json answer = {{"id", bp.id}, {"verified", bp.bound}, {"source", {{"path", path}}}};
    if (bp.bound) answer["line"] = bp.line;
    if (!bp.message.empty()) answer["message"] = bp.message;
    out.push_back(answer);
  }
  channel_.respond(request, {{"breakpoints", out}});
}

}  // namespace pipette::dap
