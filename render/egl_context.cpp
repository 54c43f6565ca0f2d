// EGL backend: an OpenGL 3.3 core context on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless:
// a GPU's render node when there is one, else llvmpipe), or on the default display without that
// extension. No window surface: EGL_KHR_surfaceless_context, else a 1 x 1 pbuffer; drawing goes into a
// Framebuffer object of the image's size.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "render/gl_backends.hpp"

namespace flapsim::render {
namespace {

constexpr const char* kBackend = "EGL";

bool has_extension(const char* extensions, const char* name) {
  if (!extensions) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(extensions, name); p; p = std::strstr(p + n, name))
    if ((p == extensions || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// The EGL entry points used, looked up in libEGL.
struct Egl {
  PFNEGLGETPROCADDRESSPROC GetProcAddress;
  PFNEGLQUERYSTRINGPROC QueryString;
  PFNEGLGETDISPLAYPROC GetDisplay;
  PFNEGLINITIALIZEPROC Initialize;
  PFNEGLTERMINATEPROC Terminate;
  PFNEGLBINDAPIPROC BindAPI;
  PFNEGLCHOOSECONFIGPROC ChooseConfig;
  PFNEGLCREATECONTEXTPROC CreateContext;
  PFNEGLDESTROYCONTEXTPROC DestroyContext;
  PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface;
  PFNEGLDESTROYSURFACEPROC DestroySurface;
  PFNEGLMAKECURRENTPROC MakeCurrent;
  PFNEGLGETERRORPROC GetError;

  explicit Egl(void* lib)
      : GetProcAddress(library_function<PFNEGLGETPROCADDRESSPROC>(kBackend, lib, "eglGetProcAddress")),
        QueryString(library_function<PFNEGLQUERYSTRINGPROC>(kBackend, lib, "eglQueryString")),
        GetDisplay(library_function<PFNEGLGETDISPLAYPROC>(kBackend, lib, "eglGetDisplay")),
        Initialize(library_function<PFNEGLINITIALIZEPROC>(kBackend, lib, "eglInitialize")),
        Terminate(library_function<PFNEGLTERMINATEPROC>(kBackend, lib, "eglTerminate")),
        BindAPI(library_function<PFNEGLBINDAPIPROC>(kBackend, lib, "eglBindAPI")),
        ChooseConfig(library_function<PFNEGLCHOOSECONFIGPROC>(kBackend, lib, "eglChooseConfig")),
        CreateContext(library_function<PFNEGLCREATECONTEXTPROC>(kBackend, lib, "eglCreateContext")),
        DestroyContext(library_function<PFNEGLDESTROYCONTEXTPROC>(kBackend, lib, "eglDestroyContext")),
        CreatePbufferSurface(library_function<PFNEGLCREATEPBUFFERSURFACEPROC>(kBackend, lib, "eglCreatePbufferSurface")),
        DestroySurface(library_function<PFNEGLDESTROYSURFACEPROC>(kBackend, lib, "eglDestroySurface")),
        MakeCurrent(library_function<PFNEGLMAKECURRENTPROC>(kBackend, lib, "eglMakeCurrent")),
        GetError(library_function<PFNEGLGETERRORPROC>(kBackend, lib, "eglGetError")) {}
};

class EglContext final : public GlContext {
 public:
  EglContext() : GlContext(GlBackend::Egl), egl_(open_library(kBackend, {"libEGL.so.1", "libEGL.so"})) {
    try {
      open_display();
      create_context();
      auto get_proc_address = egl_.GetProcAddress;
      load([get_proc_address](const char* name) { return reinterpret_cast<void*>(get_proc_address(name)); });
    } catch (...) {
      release();
      throw;
    }
  }
  ~EglContext() override { release(); }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(egl_.GetError()));
    throw GlUnavailable(std::string(kBackend) + ": " + what + " on the " + platform_ + " display (EGL error " + code + ")");
  }

  void open_display() {
    const char* client_extensions = egl_.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl_.GetProcAddress("eglGetPlatformDisplayEXT"));
    if (has_extension(client_extensions, "EGL_MESA_platform_surfaceless") && get_platform_display) {
      platform_ = "surfaceless";
      display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    } else {
      platform_ = "default";
      display_ = egl_.GetDisplay(EGL_DEFAULT_DISPLAY);
    }
    if (display_ == EGL_NO_DISPLAY) fail("no display");
    EGLint major = 0, minor = 0;
    if (!egl_.Initialize(display_, &major, &minor)) {
      display_ = EGL_NO_DISPLAY;
      fail("eglInitialize failed");
    }
  }

  void create_context() {
    if (!egl_.BindAPI(EGL_OPENGL_API)) fail("no desktop OpenGL (eglBindAPI)");
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                     EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!egl_.ChooseConfig(display_, config_attribs, &config, 1, &configs) || configs < 1)
      fail("no RGBA8 OpenGL config with pbuffers");
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = egl_.CreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) fail("no OpenGL 3.3 core context (eglCreateContext)");
    if (!has_extension(egl_.QueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
      const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
      surface_ = egl_.CreatePbufferSurface(display_, config, pbuffer_attribs);
      if (surface_ == EGL_NO_SURFACE) fail("no pbuffer surface");
    }
    if (!egl_.MakeCurrent(display_, surface_, surface_, context_)) fail("eglMakeCurrent failed");
  }

  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) egl_.DestroyContext(display_, context_);
    if (surface_ != EGL_NO_SURFACE) egl_.DestroySurface(display_, surface_);
    egl_.Terminate(display_);
    display_ = EGL_NO_DISPLAY;
  }

  Egl egl_;
  std::string platform_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context() {
  const MesaAllocationsUncounted uncounted;
  return std::make_unique<EglContext>();
}

}  // namespace flapsim::render
