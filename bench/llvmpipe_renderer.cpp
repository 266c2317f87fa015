// LlvmpipeRenderer: EGL surfaceless display -> GL 3.3 core context -> FBO; GL entry points are
// fetched with eglGetProcAddress so only libEGL is linked.
#include "bench/llvmpipe_renderer.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <chrono>

namespace pipette::bench {

namespace {

#define PIPETTE_GL_FUNCTIONS(X)                                                                   \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers) X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)   \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers) X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer) \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)                                          \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)                                  \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus) X(PFNGLVIEWPORTPROC, glViewport)   \
  X(PFNGLCREATESHADERPROC, glCreateShader) X(PFNGLSHADERSOURCEPROC, glShaderSource)               \
  X(PFNGLCOMPILESHADERPROC, glCompileShader) X(PFNGLGETSHADERIVPROC, glGetShaderiv)               \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog) X(PFNGLCREATEPROGRAMPROC, glCreateProgram)     \
  X(PFNGLATTACHSHADERPROC, glAttachShader) X(PFNGLLINKPROGRAMPROC, glLinkProgram)                 \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv) X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)     \
  X(PFNGLUSEPROGRAMPROC, glUseProgram) X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)             \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray) X(PFNGLGENBUFFERSPROC, glGenBuffers)             \
  X(PFNGLBINDBUFFERPROC, glBindBuffer) X(PFNGLBUFFERDATAPROC, glBufferData)                       \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                                          \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)                                  \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation) X(PFNGLUNIFORM1FVPROC, glUniform1fv)       \
  X(PFNGLUNIFORM3FVPROC, glUniform3fv) X(PFNGLUNIFORMMATRIX3FVPROC, glUniformMatrix3fv)           \
  X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv) X(PFNGLCLEARCOLORPROC, glClearColor)           \
  X(PFNGLCLEARPROC, glClear) X(PFNGLENABLEPROC, glEnable) X(PFNGLDISABLEPROC, glDisable)          \
  X(PFNGLDRAWELEMENTSPROC, glDrawElements) X(PFNGLFINISHPROC, glFinish)                           \
  X(PFNGLREADPIXELSPROC, glReadPixels) X(PFNGLGETSTRINGPROC, glGetString)                         \
  X(PFNGLDEPTHFUNCPROC, glDepthFunc) X(PFNGLPIXELSTOREIPROC, glPixelStorei)                     \
  X(PFNGLUNIFORM2FVPROC, glUniform2fv) X(PFNGLUNIFORM1IPROC, glUniform1i)                         \
  X(PFNGLGENTEXTURESPROC, glGenTextures) X(PFNGLBINDTEXTUREPROC, glBindTexture)                   \
  X(PFNGLACTIVETEXTUREPROC, glActiveTexture) X(PFNGLTEXIMAGE2DPROC, glTexImage2D)                 \
  X(PFNGLTEXPARAMETERIPROC, glTexParameteri)

}  // namespace

struct LlvmpipeRenderer::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  uint32_t width = 0, height = 0;
  GLuint program = 0, vao = 0, indexBuffer = 0;
  GLsizei indexCount = 0;
#define PIPETTE_DECLARE(type, name) type name = nullptr;
  PIPETTE_GL_FUNCTIONS(PIPETTE_DECLARE)
#undef PIPETTE_DECLARE
};

LlvmpipeRenderer::LlvmpipeRenderer(uint32_t width, uint32_t height) : s_(std::make_unique<State>()) {
  s_->width = width;
  s_->height = height;
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) { error_ = "EGL has no eglGetPlatformDisplayEXT"; return; }
  s_->display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (s_->display == EGL_NO_DISPLAY || !eglInitialize(s_->display, nullptr, nullptr)) {
    error_ = "cannot open Mesa's surfaceless EGL display";
    return;
  }
  eglBindAPI(EGL_OPENGL_API);
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  s_->context = eglCreateContext(s_->display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, contextAttributes);
  if (s_->context == EGL_NO_CONTEXT || !eglMakeCurrent(s_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, s_->context)) {
    error_ = "cannot create an OpenGL 3.3 core context";
    return;
  }
#define PIPETTE_LOAD(type, name) s_->name = reinterpret_cast<type>(eglGetProcAddress(#name));
  PIPETTE_GL_FUNCTIONS(PIPETTE_LOAD)
#undef PIPETTE_LOAD
  State& g = *s_;
  GLuint fbo, color, depth;
  g.glGenFramebuffers(1, &fbo);
  g.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  g.glGenRenderbuffers(1, &color);
  g.glBindRenderbuffer(GL_RENDERBUFFER, color);
  g.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  g.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  g.glGenRenderbuffers(1, &depth);
  g.glBindRenderbuffer(GL_RENDERBUFFER, depth);
  g.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  g.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (g.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) error_ = "incomplete FBO";
  g.glViewport(0, 0, width, height);
  g.glEnable(GL_DEPTH_TEST);
  g.glDepthFunc(GL_LESS);
  g.glDisable(GL_CULL_FACE);
}

LlvmpipeRenderer::~LlvmpipeRenderer() {
  if (s_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(s_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (s_->context != EGL_NO_CONTEXT) eglDestroyContext(s_->display, s_->context);
    eglTerminate(s_->display);
  }
}

std::string LlvmpipeRenderer::rendererName() const {
  const GLubyte* name = ok() ? s_->glGetString(GL_RENDERER) : nullptr;
  return name ? reinterpret_cast<const char*>(name) : "unknown";
}

bool LlvmpipeRenderer::setProgram(const std::string& vertexSource, const std::string& fragmentSource) {
  State& g = *s_;
  auto compile = [&](GLenum type, const std::string& source) -> GLuint {
    GLuint shader = g.glCreateShader(type);
    const char* text = source.c_str();
    g.glShaderSource(shader, 1, &text, nullptr);
    g.glCompileShader(shader);
    GLint ok = 0;
    g.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      g.glGetShaderInfoLog(shader, sizeof log, nullptr, log);
      error_ = std::string("llvmpipe compile error: ") + log;
    }
    return shader;
  };
  g.program = g.glCreateProgram();
  g.glAttachShader(g.program, compile(GL_VERTEX_SHADER, vertexSource));
  g.glAttachShader(g.program, compile(GL_FRAGMENT_SHADER, fragmentSource));
  g.glLinkProgram(g.program);
  GLint linked = 0;
  g.glGetProgramiv(g.program, GL_LINK_STATUS, &linked);
  if (!linked && error_.empty()) {
    char log[2048] = {};
    g.glGetProgramInfoLog(g.program, sizeof log, nullptr, log);
    error_ = std::string("llvmpipe link error: ") + log;
  }
  g.glUseProgram(g.program);
  return ok();
}

void LlvmpipeRenderer::setMesh(const GlMesh& mesh) {
  State& g = *s_;
  g.glGenVertexArrays(1, &g.vao);
  g.glBindVertexArray(g.vao);
  const std::vector<float>* streams[3] = {&mesh.positions, &mesh.normals, &mesh.colors};
  for (GLuint location = 0; location < 3; ++location) {
    GLuint buffer;
    g.glGenBuffers(1, &buffer);
    g.glBindBuffer(GL_ARRAY_BUFFER, buffer);
    g.glBufferData(GL_ARRAY_BUFFER, streams[location]->size() * sizeof(float), streams[location]->data(), GL_STATIC_DRAW);
    g.glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    g.glEnableVertexAttribArray(location);
  }
  g.glGenBuffers(1, &g.indexBuffer);
  g.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indexBuffer);
  g.glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * 4, mesh.indices.data(), GL_STATIC_DRAW);
  g.indexCount = static_cast<GLsizei>(mesh.indices.size());
}

void LlvmpipeRenderer::setUniforms(const std::vector<GlUniform>& uniforms) {
  State& g = *s_;
  for (const GlUniform& u : uniforms) {
    GLint location = g.glGetUniformLocation(g.program, u.name.c_str());
    if (location < 0) continue;
    switch (u.values.size()) {
      case 1: g.glUniform1fv(location, 1, u.values.data()); break;
      case 2: g.glUniform2fv(location, 1, u.values.data()); break;
      case 3: g.glUniform3fv(location, 1, u.values.data()); break;
      case 9: g.glUniformMatrix3fv(location, 1, GL_FALSE, u.values.data()); break;
      case 16: g.glUniformMatrix4fv(location, 1, GL_FALSE, u.values.data()); break;
      default: break;
    }
  }
}

void LlvmpipeRenderer::setTexture(uint32_t unit, const std::string& sampler, const std::vector<GlTextureLevel>& levels) {
  State& g = *s_;
  GLuint texture = 0;
  g.glGenTextures(1, &texture);
  g.glActiveTexture(GL_TEXTURE0 + unit);
  g.glBindTexture(GL_TEXTURE_2D, texture);
  for (size_t level = 0; level < levels.size(); ++level)
    g.glTexImage2D(GL_TEXTURE_2D, GLint(level), GL_RGBA8, levels[level].width, levels[level].height, 0, GL_RGBA,
                   GL_FLOAT, levels[level].rgba);
  g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  g.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(levels.size()) - 1);
  const GLint location = g.glGetUniformLocation(g.program, sampler.c_str());
  if (location >= 0) g.glUniform1i(location, GLint(unit));
}

double LlvmpipeRenderer::drawFrame() {
  State& g = *s_;
  auto start = std::chrono::steady_clock::now();
  g.glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  g.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  g.glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
  g.glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<uint8_t> LlvmpipeRenderer::readRgba8() const {
  std::vector<uint8_t> pixels(size_t(s_->width) * s_->height * 4);
  s_->glPixelStorei(GL_PACK_ALIGNMENT, 1);
  s_->glReadPixels(0, 0, s_->width, s_->height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

}  // namespace pipette::bench
