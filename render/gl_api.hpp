// The OpenGL 3.3 core functions the renderer and the Dear ImGui backend call, as a table of function
// pointers loaded through the current context's get-proc-address (OSMesaGetProcAddress or
// eglGetProcAddress). Two different libraries can provide GL here, so nothing links libGL and nothing
// relies on GL_GLEXT_PROTOTYPES: <GL/glcorearb.h> gives the types, constants and PFNGL...PROC typedefs,
// and each function is a pointer named like the GL entry point in namespace flapsim::gl. Code that calls
// GL brings those names in with `using namespace flapsim::gl;` (render/imgui_gl_loader.hpp does it for the
// ImGui backend, which is compiled unmodified from Debian's libimgui-dev examples).
//
// Never include <GL/gl.h> or <GL/osmesa.h> in a file that includes this one: they declare the same names
// as real functions.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <GL/glcorearb.h>

// X(UPPER, Name): the function glName of type PFNGLUPPERPROC.
#define FLAPSIM_GL_FUNCTIONS(X)                                   \
  X(ACTIVETEXTURE, ActiveTexture)                                 \
  X(ATTACHSHADER, AttachShader)                                   \
  X(BINDBUFFER, BindBuffer)                                       \
  X(BINDFRAMEBUFFER, BindFramebuffer)                             \
  X(BINDRENDERBUFFER, BindRenderbuffer)                           \
  X(BINDSAMPLER, BindSampler)                                     \
  X(BINDTEXTURE, BindTexture)                                     \
  X(BINDVERTEXARRAY, BindVertexArray)                             \
  X(BLITFRAMEBUFFER, BlitFramebuffer)                             \
  X(BLENDEQUATION, BlendEquation)                                 \
  X(BLENDEQUATIONSEPARATE, BlendEquationSeparate)                 \
  X(BLENDFUNCSEPARATE, BlendFuncSeparate)                         \
  X(BUFFERDATA, BufferData)                                       \
  X(BUFFERSUBDATA, BufferSubData)                                 \
  X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus)               \
  X(CLEAR, Clear)                                                 \
  X(CLEARCOLOR, ClearColor)                                       \
  X(COMPILESHADER, CompileShader)                                 \
  X(CREATEPROGRAM, CreateProgram)                                 \
  X(CREATESHADER, CreateShader)                                   \
  X(DELETEBUFFERS, DeleteBuffers)                                 \
  X(DELETEFRAMEBUFFERS, DeleteFramebuffers)                       \
  X(DELETEPROGRAM, DeleteProgram)                                 \
  X(DELETERENDERBUFFERS, DeleteRenderbuffers)                     \
  X(DELETESHADER, DeleteShader)                                   \
  X(DELETETEXTURES, DeleteTextures)                               \
  X(DELETEVERTEXARRAYS, DeleteVertexArrays)                       \
  X(DEPTHFUNC, DepthFunc)                                         \
  X(DEPTHMASK, DepthMask)                                         \
  X(DETACHSHADER, DetachShader)                                   \
  X(DISABLE, Disable)                                             \
  X(DRAWARRAYS, DrawArrays)                                       \
  X(DRAWELEMENTS, DrawElements)                                   \
  X(DRAWELEMENTSBASEVERTEX, DrawElementsBaseVertex)               \
  X(ENABLE, Enable)                                               \
  X(ENABLEVERTEXATTRIBARRAY, EnableVertexAttribArray)             \
  X(FINISH, Finish)                                               \
  X(FRAMEBUFFERRENDERBUFFER, FramebufferRenderbuffer)             \
  X(GENBUFFERS, GenBuffers)                                       \
  X(GENFRAMEBUFFERS, GenFramebuffers)                             \
  X(GENRENDERBUFFERS, GenRenderbuffers)                           \
  X(GENTEXTURES, GenTextures)                                     \
  X(GENVERTEXARRAYS, GenVertexArrays)                             \
  X(GETATTRIBLOCATION, GetAttribLocation)                         \
  X(GETERROR, GetError)                                           \
  X(GETINTEGERV, GetIntegerv)                                     \
  X(GETPROGRAMINFOLOG, GetProgramInfoLog)                         \
  X(GETPROGRAMIV, GetProgramiv)                                   \
  X(GETSHADERINFOLOG, GetShaderInfoLog)                           \
  X(GETSHADERIV, GetShaderiv)                                     \
  X(GETSTRING, GetString)                                         \
  X(GETSTRINGI, GetStringi)                                       \
  X(GETUNIFORMLOCATION, GetUniformLocation)                       \
  X(ISENABLED, IsEnabled)                                         \
  X(LINKPROGRAM, LinkProgram)                                     \
  X(PIXELSTOREI, PixelStorei)                                     \
  X(POLYGONMODE, PolygonMode)                                     \
  X(READPIXELS, ReadPixels)                                       \
  X(RENDERBUFFERSTORAGE, RenderbufferStorage)                     \
  X(RENDERBUFFERSTORAGEMULTISAMPLE, RenderbufferStorageMultisample) \
  X(SCISSOR, Scissor)                                             \
  X(SHADERSOURCE, ShaderSource)                                   \
  X(TEXIMAGE2D, TexImage2D)                                       \
  X(TEXPARAMETERI, TexParameteri)                                 \
  X(UNIFORM1F, Uniform1f)                                         \
  X(UNIFORM1I, Uniform1i)                                         \
  X(UNIFORM2F, Uniform2f)                                         \
  X(UNIFORM3F, Uniform3f)                                         \
  X(UNIFORMMATRIX4FV, UniformMatrix4fv)                           \
  X(USEPROGRAM, UseProgram)                                       \
  X(VERTEXATTRIBPOINTER, VertexAttribPointer)                     \
  X(VIEWPORT, Viewport)

namespace flapsim::gl {

#define FLAPSIM_GL_DECLARE(UPPER, Name) extern PFNGL##UPPER##PROC gl##Name;
FLAPSIM_GL_FUNCTIONS(FLAPSIM_GL_DECLARE)
#undef FLAPSIM_GL_DECLARE

// Looks every function up with `get_proc_address` (the current context's); returns the names it could
// not find (empty: all loaded). Call with a context current, once per context made current.
using GetProcAddress = std::function<void*(const char* name)>;
std::vector<std::string> load_functions(const GetProcAddress& get_proc_address);

}  // namespace flapsim::gl
