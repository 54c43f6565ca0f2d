// The two context backends (render/osmesa_context.cpp, render/egl_context.cpp) and the dlopen helpers
// they share. Internal to render/.
#pragma once

#include <initializer_list>
#include <memory>
#include <string>

#include "render/gl_context.hpp"

namespace flapsim::render {

// Both throw GlUnavailable "<Backend>: <what failed>".
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_egl_context();

// Opens the first library of `names` that loads (they stay loaded for the process's life: Mesa does not
// support being unloaded). Throws GlUnavailable "<backend>: cannot open <names>: <dlerror>".
void* open_library(const char* backend, std::initializer_list<const char*> names);
// The address of `symbol` in `library`; throws GlUnavailable "<backend>: <library> has no <symbol>".
void* library_symbol(const char* backend, void* library, const char* symbol);

// Mesa keeps a few hundred bytes per context that it never frees. While one of these lives (around a
// context's creation), LeakSanitizer does not count allocations as leaks, so sanitizer builds report the
// program's own leaks only; elsewhere it does nothing.
class MesaAllocationsUncounted {
 public:
  MesaAllocationsUncounted();
  ~MesaAllocationsUncounted();
  MesaAllocationsUncounted(const MesaAllocationsUncounted&) = delete;
  MesaAllocationsUncounted& operator=(const MesaAllocationsUncounted&) = delete;
};

template <class Function>
Function library_function(const char* backend, void* library, const char* symbol) {
  return reinterpret_cast<Function>(library_symbol(backend, library, symbol));
}

}  // namespace flapsim::render
