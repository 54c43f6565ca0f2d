// OSMesa backend: an OpenGL 3.3 core context rendered by Mesa in software (llvmpipe). Its default
// framebuffer is a tiny client buffer; drawing goes into a Framebuffer object of the image's size.
#include <GL/osmesa.h>

#include <array>

#include "render/gl_backends.hpp"

namespace flapsim::render {
namespace {

constexpr const char* kBackend = "OSMesa";

using CreateContextAttribs = OSMesaContext (*)(const int* attribs, OSMesaContext share);
using MakeCurrent = GLboolean (*)(OSMesaContext, void* buffer, GLenum type, GLsizei width, GLsizei height);
using DestroyContext = void (*)(OSMesaContext);
using GetProcAddress = OSMESAproc (*)(const char* name);

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : GlContext(GlBackend::OSMesa) {
    void* library = open_library(kBackend, {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"});
    auto create = library_function<CreateContextAttribs>(kBackend, library, "OSMesaCreateContextAttribs");
    auto make_current = library_function<MakeCurrent>(kBackend, library, "OSMesaMakeCurrent");
    destroy_ = library_function<DestroyContext>(kBackend, library, "OSMesaDestroyContext");
    auto get_proc_address = library_function<GetProcAddress>(kBackend, library, "OSMesaGetProcAddress");
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = create(attribs, nullptr);
    if (!context_) throw GlUnavailable("OSMesa: OSMesaCreateContextAttribs gave no OpenGL 3.3 core context");
    try {
      if (!make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide))
        throw GlUnavailable("OSMesa: OSMesaMakeCurrent failed");
      load([get_proc_address](const char* name) { return reinterpret_cast<void*>(get_proc_address(name)); });
    } catch (...) {
      destroy_(context_);
      throw;
    }
  }
  ~OsMesaContext() override { destroy_(context_); }

 private:
  static constexpr int kSide = 4;
  std::array<unsigned char, 4 * kSide * kSide> buffer_{};  // the unused default framebuffer, RGBA
  OSMesaContext context_ = nullptr;
  DestroyContext destroy_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
  const MesaAllocationsUncounted uncounted;
  return std::make_unique<OsMesaContext>();
}

}  // namespace flapsim::render
