// The glslang C++ API calls, in the order glslang wants them. For SPIR-V, targets Vulkan 1.0 /
// SPIR-V 1.0 with Vulkan rules relaxed, so loose uniforms land in gl_DefaultUniformBlock (set 0,
// binding 0 unless taken) and GL-style `in`/`out` without layout(location) get locations
// assigned. For OpenGL, no client and no target: glslang then checks GLSL as glslangValidator
// does without -V or -G (every version from 100 and 110 on, the compatibility profile).
#include "frontend/glslang_session.hpp"

#include <glslang/MachineIndependent/iomapper.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>

#include "frontend/glslang_log.hpp"

namespace pipette::frontend {

void initializeGlslangOnce() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

namespace {

EShMessages messageFlags(GlslangTarget target, bool debugInfo) {
  if (target == GlslangTarget::OpenGl) return EShMsgDefault;
  int flags = EShMsgSpvRules | EShMsgVulkanRules;
  if (debugInfo) flags |= EShMsgDebugInfo;
  return static_cast<EShMessages>(flags);
}

}  // namespace

GlslangSession::GlslangSession(const ShaderSource& source, const SourceText& text, const LoweringPlan& plan,
                               bool debugInfo, GlslangTarget target)
    : path_(source.path), text_(text), plan_(plan), debugInfo_(debugInfo), target_(target) {
  initializeGlslangOnce();
  EShLanguage stage = source.stage == ShaderStage::Vertex ? EShLangVertex : EShLangFragment;
  stage_ = stage;
  shader_ = std::make_unique<glslang::TShader>(stage);
  // glslang keeps these pointers until parse(), so they live in the session.
  compiledText_ = textForGlslang(plan_, text_.text());
  string_ = compiledText_.c_str();
  length_ = static_cast<int>(compiledText_.size());
  name_ = path_.c_str();
  shader_->setStringsWithLengthsAndNames(&string_, &length_, &name_, 1);
  shader_->setPreamble(plan_.preamble.c_str());
  if (target_ == GlslangTarget::OpenGl) {
    shader_->setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientNone, 0);
    shader_->setEnvClient(glslang::EShClientNone, glslang::EShTargetClientVersion(0));
    shader_->setEnvTarget(glslang::EShTargetNone, glslang::EShTargetLanguageVersion(0));
    return;
  }
  shader_->setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
  shader_->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader_->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  shader_->setEnvInputVulkanRulesRelaxed();
  shader_->setAutoMapLocations(true);
  shader_->setAutoMapBindings(true);
  // Not shader_->setDebugInfo(): in glslang 12 it makes the parser emit lexical-scope nodes
  // that GlslangToSpv then turns into NonSemantic debug scopes without having started them,
  // and crashes (a function with an early `return` inside braces is enough). OpLine and
  // OpSource come from SpvOptions::generateDebugInfo alone.
}

GlslangSession::~GlslangSession() {
  program_.reset();  // the program refers to the shader
  shader_.reset();
}

void GlslangSession::addLog(const char* log, std::vector<Diagnostic>& diagnostics) const {
  GlslangLogContext context{path_, &text_, plan_.forceVersion};
  for (Diagnostic& d : parseGlslangLog(log ? log : "", context)) diagnostics.push_back(std::move(d));
}

bool GlslangSession::parse(std::vector<Diagnostic>& diagnostics) {
  // Without #version (or with a forced one) the plan's version and profile hold.
  EProfile profile = plan_.es              ? EEsProfile
                     : plan_.compatibility ? ECompatibilityProfile
                     : plan_.forceVersion  ? ECoreProfile
                                           : ENoProfile;
  int defaultVersion = plan_.version > 0 ? plan_.version : 110;
  glslang::TShader::ForbidIncluder includer;
  bool ok = shader_->parse(GetDefaultResources(), defaultVersion, profile, plan_.forceVersion,
                           false, messageFlags(target_, debugInfo_), includer);
  addLog(shader_->getInfoLog(), diagnostics);
  // glslang can report an error (e.g. for the compatibility profile) and still return true.
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Severity::Error) ok = false;
  return ok;
}

const glslang::TIntermediate* GlslangSession::intermediate() const { return shader_->getIntermediate(); }

AstFacts GlslangSession::astFacts() const {
  const glslang::TIntermediate* intermediate = shader_->getIntermediate();
  return intermediate ? collectAstFacts(*intermediate) : AstFacts{};
}

bool GlslangSession::link(std::vector<Diagnostic>& diagnostics) {
  program_ = std::make_unique<glslang::TProgram>();
  program_->addShader(shader_.get());
  if (!program_->link(messageFlags(target_, debugInfo_))) {
    addLog(program_->getInfoLog(), diagnostics);
    return false;
  }
  // The GLSL resolver reserves explicit locations before assigning the rest (the default
  // resolver would hand out location 0 again next to a layout(location = 0) input).
  glslang::TIntermediate* intermediate = program_->getIntermediate(static_cast<EShLanguage>(stage_));
  glslang::TDefaultGlslIoResolver resolver(*intermediate);
  glslang::TGlslIoMapper mapper;
  if (!program_->mapIO(&resolver, &mapper)) {
    addLog(program_->getInfoLog(), diagnostics);
    return false;
  }
  return true;
}

bool GlslangSession::generateSpirv(std::vector<uint32_t>& words, std::vector<Diagnostic>& diagnostics) {
  glslang::TIntermediate* intermediate = program_->getIntermediate(static_cast<EShLanguage>(stage_));
  glslang::SpvOptions options;
  options.generateDebugInfo = debugInfo_;
  options.disableOptimizer = true;
  options.validate = false;
  spv::SpvBuildLogger logger;
  std::vector<unsigned int> spirv;
  glslang::GlslangToSpv(*intermediate, spirv, &logger, &options);
  std::string messages = logger.getAllMessages();
  if (!messages.empty()) {
    Severity severity = messages.find("error") != std::string::npos ? Severity::Error : Severity::Warning;
    diagnostics.push_back({severity, path_, 0, 0, "SPIR-V generation: " + messages, ""});
    if (severity == Severity::Error) return false;
  }
  words.assign(spirv.begin(), spirv.end());
  return !words.empty();
}

int GlslangSession::version() const {
  const glslang::TIntermediate* intermediate = shader_->getIntermediate();
  return intermediate ? intermediate->getVersion() : 0;
}

bool GlslangSession::es() const {
  const glslang::TIntermediate* intermediate = shader_->getIntermediate();
  return intermediate && intermediate->getProfile() == EEsProfile;
}

}  // namespace pipette::frontend
