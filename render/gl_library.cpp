// dlopen and dlsym for the context backends, with failures as GlUnavailable messages; Mesa's own
// allocations kept out of leak reports.
#include <dlfcn.h>

#include <string>

#ifdef __SANITIZE_ADDRESS__
#include <sanitizer/lsan_interface.h>
#endif

#include "render/gl_backends.hpp"

namespace flapsim::render {

void* open_library(const char* backend, std::initializer_list<const char*> names) {
  std::string errors;
  for (const char* name : names) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
    errors += (errors.empty() ? "" : ", ") + std::string(dlerror());
  }
  throw GlUnavailable(std::string(backend) + ": " + errors);
}

void* library_symbol(const char* backend, void* library, const char* symbol) {
  if (void* address = dlsym(library, symbol)) return address;
  throw GlUnavailable(std::string(backend) + ": the library has no " + symbol);
}

#ifdef __SANITIZE_ADDRESS__
MesaAllocationsUncounted::MesaAllocationsUncounted() { __lsan_disable(); }
MesaAllocationsUncounted::~MesaAllocationsUncounted() { __lsan_enable(); }
#else
MesaAllocationsUncounted::MesaAllocationsUncounted() = default;
MesaAllocationsUncounted::~MesaAllocationsUncounted() = default;
#endif

}  // namespace flapsim::render
