// mesa_compile: the reference the frontend's accept/reject corpus is checked against. Compiles
// GLSL with Mesa (llvmpipe, on an EGL surfaceless display) the way an application would:
// glCompileShader per stage, then glLinkProgram, and prints each info log and the verdict.
//
//   mesa_compile CASE...      where a CASE is FILE or VERTEX_FILE+FRAGMENT_FILE
//
// The context fits the shader's own #version, as a student's program would create it: GLSL ES
// (or no #version with a `precision` statement) -> an OpenGL ES 3 context; `core`, or 150 and
// later without a profile -> a desktop core context; anything older or `compatibility` -> a
// desktop compatibility context. A lone ES stage is linked with a minimal partner stage, since
// OpenGL ES links only programs with both; a lone desktop stage is linked alone.
//
// Output, per case: `case CASE`, then `compile FILE: ok|error` and `link: ok|error|skipped`, each
// followed by its info log indented by two spaces, then `verdict: accept|reject`. Exit 2 when no
// context of a kind a case needs can be made.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/shader_source.hpp"
#include "frontend/source_text.hpp"
#include "frontend/version_directive.hpp"

namespace {

namespace fe = pipette::frontend;

enum class ContextKind { Compatibility, Core, Es };

const char* kindName(ContextKind kind) {
  return kind == ContextKind::Es ? "es" : kind == ContextKind::Core ? "core" : "compatibility";
}

#define MESA_GL_FUNCTIONS(X)                                                                   \
  X(PFNGLCREATESHADERPROC, glCreateShader) X(PFNGLSHADERSOURCEPROC, glShaderSource)            \
  X(PFNGLCOMPILESHADERPROC, glCompileShader) X(PFNGLGETSHADERIVPROC, glGetShaderiv)            \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog) X(PFNGLDELETESHADERPROC, glDeleteShader)    \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram) X(PFNGLATTACHSHADERPROC, glAttachShader)          \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram) X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)              \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog) X(PFNGLDELETEPROGRAMPROC, glDeleteProgram) \
  X(PFNGLGETSTRINGPROC, glGetString)

struct Gl {
#define MESA_DECLARE(type, name) type name = nullptr;
  MESA_GL_FUNCTIONS(MESA_DECLARE)
#undef MESA_DECLARE
};

class Contexts {
 public:
  Contexts() {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay) display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ != EGL_NO_DISPLAY && !eglInitialize(display_, nullptr, nullptr)) display_ = EGL_NO_DISPLAY;
  }
  ~Contexts() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    for (auto& [kind, context] : contexts_) eglDestroyContext(display_, context);
    eglTerminate(display_);
  }

  // Makes a context of `kind` current (creating it the first time); false when Mesa has none.
  bool use(ContextKind kind, Gl& gl) {
    if (display_ == EGL_NO_DISPLAY) return false;
    auto it = contexts_.find(kind);
    bool fresh = it == contexts_.end();
    if (fresh) it = contexts_.emplace(kind, create(kind)).first;
    if (it->second == EGL_NO_CONTEXT) return false;
    if (current_ && *current_ != kind) {  // one current context per thread, whatever its API
      eglBindAPI(apiOf(*current_));
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglBindAPI(apiOf(kind));
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, it->second)) return false;
    current_ = kind;
#define MESA_LOAD(type, name) gl.name = reinterpret_cast<type>(eglGetProcAddress(#name));
    MESA_GL_FUNCTIONS(MESA_LOAD)
#undef MESA_LOAD
    if (fresh)
      std::printf("context %s: %s, GLSL %s\n", kindName(kind), reinterpret_cast<const char*>(gl.glGetString(GL_VERSION)),
                  reinterpret_cast<const char*>(gl.glGetString(GL_SHADING_LANGUAGE_VERSION)));
    return true;
  }

 private:
  static EGLenum apiOf(ContextKind kind) { return kind == ContextKind::Es ? EGL_OPENGL_ES_API : EGL_OPENGL_API; }

  EGLContext create(ContextKind kind) {
    eglBindAPI(apiOf(kind));
    std::vector<EGLint> attributes;
    if (kind == ContextKind::Es) {
      attributes = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2};
    } else {
      // Mesa gives the highest version it has for the profile asked.
      attributes = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                    kind == ContextKind::Core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                              : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT};
    }
    attributes.push_back(EGL_NONE);
    return eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes.data());
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  std::optional<ContextKind> current_;
  std::map<ContextKind, EGLContext> contexts_;
};

struct StageFile {
  std::string path;
  std::string text;
  fe::ShaderStage stage = fe::ShaderStage::Vertex;
};

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

// An ES file makes the case ES: a WebGL 1 vertex shader has neither #version nor precision, and
// only its fragment shader tells.
ContextKind contextFor(const std::vector<StageFile>& files) {
  ContextKind kind = ContextKind::Compatibility;
  for (const StageFile& file : files) {
    fe::VersionDirective v = fe::findVersionDirective(fe::SourceText(file.text));
    if (v.es) return ContextKind::Es;
    if (v.profile == "core" || (v.profile.empty() && v.number >= 150)) kind = ContextKind::Core;
  }
  return kind;
}

// The fragment shader's inputs as `qualifiers type name` (one per declaration, at file scope):
// `varying vec2 v_uv;`, `flat in int v_id;`, with any precision qualifier left out.
std::vector<std::string> fragmentInputs(const std::string& text) {
  static const std::regex kInput(
      R"(^[ \t]*((?:(?:flat|smooth|centroid)\s+)*)(?:varying|in)\s+(?:(?:lowp|mediump|highp)\s+)?(\w+)\s+(\w+)\s*;)",
      std::regex::multiline);
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), kInput); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str() + "|" + (*it)[2].str() + "|" + (*it)[3].str());
  return out;
}

// The smallest other stage for a lone ES stage, in the same GLSL ES version (a program's stages
// must share it); a vertex shader writes every input the fragment shader declares, since
// OpenGL ES refuses to link an input that no output feeds.
std::string partnerFor(const StageFile& file) {
  bool es3 = fe::findVersionDirective(fe::SourceText(file.text)).number >= 300;
  std::string version = es3 ? "#version 300 es\n" : "";
  if (file.stage == fe::ShaderStage::Vertex)
    return es3 ? version + "precision mediump float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"
               : "void main() { gl_FragColor = vec4(1.0); }\n";
  std::string declarations, writes;
  for (const std::string& input : fragmentInputs(file.text)) {
    size_t a = input.find('|'), b = input.rfind('|');
    std::string qualifiers = input.substr(0, a), type = input.substr(a + 1, b - a - 1), name = input.substr(b + 1);
    declarations += qualifiers + (es3 ? "out " : "varying ") + type + " " + name + ";\n";
    writes += "  " + name + " = " + type + "(0);\n";
  }
  return version + declarations + "void main() {\n" + writes + "  gl_Position = vec4(0.0);\n}\n";
}

void printLog(const std::string& log) {
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) std::printf("  %s\n", line.c_str());
}

// A shader's or a program's status and info log, through the matching pair of GL queries.
template <class GetIv, class GetLog>
std::string statusAndLog(GetIv getiv, GetLog getLog, GLuint object, GLenum status, bool& ok) {
  GLint value = 0, logLength = 0;
  getiv(object, status, &value);
  getiv(object, GL_INFO_LOG_LENGTH, &logLength);
  std::string log(size_t(logLength > 0 ? logLength : 1), '\0');
  getLog(object, GLsizei(log.size()), nullptr, log.data());
  ok = value != 0;
  return log.c_str();
}

GLuint compileStage(Gl& gl, const StageFile& file, bool report) {
  GLuint shader = gl.glCreateShader(file.stage == fe::ShaderStage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
  const char* text = file.text.c_str();
  const GLint length = static_cast<GLint>(file.text.size());
  gl.glShaderSource(shader, 1, &text, &length);
  gl.glCompileShader(shader);
  bool ok = false;
  std::string log = statusAndLog(gl.glGetShaderiv, gl.glGetShaderInfoLog, shader, GL_COMPILE_STATUS, ok);
  if (report) {
    std::printf("compile %s: %s\n", file.path.c_str(), ok ? "ok" : "error");
    printLog(log);
  }
  if (!ok) {
    gl.glDeleteShader(shader);
    return 0;
  }
  return shader;
}

bool linkProgram(Gl& gl, const std::vector<GLuint>& shaders) {
  GLuint program = gl.glCreateProgram();
  for (GLuint s : shaders) gl.glAttachShader(program, s);
  gl.glLinkProgram(program);
  bool ok = false;
  std::string log = statusAndLog(gl.glGetProgramiv, gl.glGetProgramInfoLog, program, GL_LINK_STATUS, ok);
  std::printf("link: %s\n", ok ? "ok" : "error");
  printLog(log);
  gl.glDeleteProgram(program);
  return ok;
}

// One case: every stage compiled, then linked. Returns false when no context could be made.
bool runCase(Contexts& contexts, const std::string& spec) {
  std::vector<StageFile> files;
  for (size_t start = 0; start <= spec.size();) {
    size_t plus = spec.find('+', start);
    std::string path = spec.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
    StageFile f{path, "", fe::stageFromPath(path).value_or(fe::ShaderStage::Vertex)};
    if (!readFile(path, f.text)) return std::fprintf(stderr, "mesa_compile: cannot read '%s'\n", path.c_str()), false;
    files.push_back(f);
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  Gl gl;
  ContextKind kind = contextFor(files);
  if (!contexts.use(kind, gl)) return std::fprintf(stderr, "mesa_compile: Mesa made no context for '%s'\n", spec.c_str()), false;
  std::printf("case %s\n", spec.c_str());
  std::vector<GLuint> shaders;
  bool compiled = true;
  for (const StageFile& f : files) {
    GLuint s = compileStage(gl, f, true);
    compiled = compiled && s != 0;
    if (s) shaders.push_back(s);
  }
  bool linked = false;
  if (!compiled) {
    std::printf("link: skipped\n");
  } else {
    if (kind == ContextKind::Es && files.size() == 1) {
      StageFile partner{"<partner>", partnerFor(files[0]),
                        files[0].stage == fe::ShaderStage::Vertex ? fe::ShaderStage::Fragment : fe::ShaderStage::Vertex};
      if (GLuint p = compileStage(gl, partner, false)) shaders.push_back(p);
    }
    linked = linkProgram(gl, shaders);
  }
  for (GLuint s : shaders) gl.glDeleteShader(s);
  std::printf("verdict: %s\n", compiled && linked ? "accept" : "reject");
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mesa_compile CASE...   (CASE: FILE or VERTEX_FILE+FRAGMENT_FILE)\n");
    return 1;
  }
  Contexts contexts;
  for (int i = 1; i < argc; ++i)
    if (!runCase(contexts, argv[i])) return 2;
  return 0;
}
