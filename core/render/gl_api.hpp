// The subset of OpenGL 3.3 core the renderer uses, as one table of function
// pointers filled through the backend's GetProcAddress. Declaring the types
// and constants here (rather than including GL headers) keeps the library free
// of any link-time or header dependency on libGL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace motionlab {
namespace render {
namespace gl {

using GLenum = unsigned int;
using GLuint = unsigned int;
using GLint = int;
using GLsizei = int;
using GLboolean = unsigned char;
using GLbitfield = unsigned int;
using GLfloat = float;
using GLdouble = double;
using GLchar = char;
using GLubyte = unsigned char;
using GLsizeiptr = std::ptrdiff_t;
using GLintptr = std::ptrdiff_t;

constexpr GLenum NO_ERROR = 0;
constexpr GLenum TRIANGLES = 0x0004;
constexpr GLbitfield DEPTH_BUFFER_BIT = 0x00000100;
constexpr GLbitfield COLOR_BUFFER_BIT = 0x00004000;
constexpr GLenum DEPTH_TEST = 0x0B71;
constexpr GLenum BLEND = 0x0BE2;
constexpr GLenum SCISSOR_TEST = 0x0C11;
constexpr GLenum CULL_FACE = 0x0B44;
constexpr GLenum MULTISAMPLE = 0x809D;
constexpr GLenum ONE = 1;
constexpr GLenum SRC_ALPHA = 0x0302;
constexpr GLenum ONE_MINUS_SRC_ALPHA = 0x0303;
constexpr GLenum LESS = 0x0201;
constexpr GLenum LEQUAL = 0x0203;
constexpr GLenum UNSIGNED_BYTE = 0x1401;
constexpr GLenum FLOAT = 0x1406;
constexpr GLenum RED = 0x1903;
constexpr GLenum RGB = 0x1907;
constexpr GLenum RGBA = 0x1908;
constexpr GLenum R8 = 0x8229;
constexpr GLenum RGBA8 = 0x8058;
constexpr GLenum DEPTH_COMPONENT24 = 0x81A6;
constexpr GLenum PACK_ALIGNMENT = 0x0D05;
constexpr GLenum UNPACK_ALIGNMENT = 0x0CF5;
constexpr GLenum FRAMEBUFFER = 0x8D40;
constexpr GLenum READ_FRAMEBUFFER = 0x8CA8;
constexpr GLenum DRAW_FRAMEBUFFER = 0x8CA9;
constexpr GLenum RENDERBUFFER = 0x8D41;
constexpr GLenum COLOR_ATTACHMENT0 = 0x8CE0;
constexpr GLenum DEPTH_ATTACHMENT = 0x8D00;
constexpr GLenum FRAMEBUFFER_COMPLETE = 0x8CD5;
constexpr GLenum NEAREST = 0x2600;
constexpr GLenum LINEAR = 0x2601;
constexpr GLenum MAX_SAMPLES = 0x8D57;
constexpr GLenum MAX_RENDERBUFFER_SIZE = 0x84E8;
constexpr GLenum MAX_TEXTURE_SIZE = 0x0D33;
constexpr GLenum VERTEX_SHADER = 0x8B31;
constexpr GLenum FRAGMENT_SHADER = 0x8B30;
constexpr GLenum COMPILE_STATUS = 0x8B81;
constexpr GLenum LINK_STATUS = 0x8B82;
constexpr GLenum ARRAY_BUFFER = 0x8892;
constexpr GLenum STREAM_DRAW = 0x88E0;
constexpr GLenum TEXTURE_2D = 0x0DE1;
constexpr GLenum TEXTURE0 = 0x84C0;
constexpr GLenum TEXTURE_MIN_FILTER = 0x2801;
constexpr GLenum TEXTURE_MAG_FILTER = 0x2800;
constexpr GLenum TEXTURE_WRAP_S = 0x2802;
constexpr GLenum TEXTURE_WRAP_T = 0x2803;
constexpr GLenum CLAMP_TO_EDGE = 0x812F;
constexpr GLenum VENDOR = 0x1F00;
constexpr GLenum RENDERER = 0x1F01;
constexpr GLenum VERSION = 0x1F02;
constexpr GLboolean FALSE_ = 0;
constexpr GLboolean TRUE_ = 1;

// X-macro: return type, name, parameter list.
#define MOTIONLAB_GL_FUNCTIONS(X)                                                              \
  X(const GLubyte*, GetString, (GLenum))                                                      \
  X(void, GetIntegerv, (GLenum, GLint*))                                                      \
  X(GLenum, GetError, (void))                                                                 \
  X(void, Viewport, (GLint, GLint, GLsizei, GLsizei))                                         \
  X(void, Scissor, (GLint, GLint, GLsizei, GLsizei))                                          \
  X(void, Enable, (GLenum))                                                                   \
  X(void, Disable, (GLenum))                                                                  \
  X(void, ClearColor, (GLfloat, GLfloat, GLfloat, GLfloat))                                   \
  X(void, ClearDepth, (GLdouble))                                                             \
  X(void, Clear, (GLbitfield))                                                                \
  X(void, BlendFuncSeparate, (GLenum, GLenum, GLenum, GLenum))                                \
  X(void, DepthFunc, (GLenum))                                                                \
  X(void, DepthMask, (GLboolean))                                                             \
  X(void, Finish, (void))                                                                     \
  X(void, PixelStorei, (GLenum, GLint))                                                       \
  X(void, ReadPixels, (GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*))                \
  X(void, GenFramebuffers, (GLsizei, GLuint*))                                                \
  X(void, DeleteFramebuffers, (GLsizei, const GLuint*))                                       \
  X(void, BindFramebuffer, (GLenum, GLuint))                                                  \
  X(void, FramebufferRenderbuffer, (GLenum, GLenum, GLenum, GLuint))                          \
  X(GLenum, CheckFramebufferStatus, (GLenum))                                                 \
  X(void, GenRenderbuffers, (GLsizei, GLuint*))                                               \
  X(void, DeleteRenderbuffers, (GLsizei, const GLuint*))                                      \
  X(void, BindRenderbuffer, (GLenum, GLuint))                                                 \
  X(void, RenderbufferStorage, (GLenum, GLenum, GLsizei, GLsizei))                            \
  X(void, RenderbufferStorageMultisample, (GLenum, GLsizei, GLenum, GLsizei, GLsizei))        \
  X(void, BlitFramebuffer,                                                                    \
    (GLint, GLint, GLint, GLint, GLint, GLint, GLint, GLint, GLbitfield, GLenum))             \
  X(GLuint, CreateShader, (GLenum))                                                           \
  X(void, ShaderSource, (GLuint, GLsizei, const GLchar* const*, const GLint*))                \
  X(void, CompileShader, (GLuint))                                                            \
  X(void, GetShaderiv, (GLuint, GLenum, GLint*))                                              \
  X(void, GetShaderInfoLog, (GLuint, GLsizei, GLsizei*, GLchar*))                             \
  X(void, DeleteShader, (GLuint))                                                             \
  X(GLuint, CreateProgram, (void))                                                            \
  X(void, AttachShader, (GLuint, GLuint))                                                     \
  X(void, BindAttribLocation, (GLuint, GLuint, const GLchar*))                                \
  X(void, LinkProgram, (GLuint))                                                              \
  X(void, GetProgramiv, (GLuint, GLenum, GLint*))                                             \
  X(void, GetProgramInfoLog, (GLuint, GLsizei, GLsizei*, GLchar*))                            \
  X(void, DeleteProgram, (GLuint))                                                            \
  X(void, UseProgram, (GLuint))                                                               \
  X(GLint, GetUniformLocation, (GLuint, const GLchar*))                                       \
  X(void, Uniform1i, (GLint, GLint))                                                          \
  X(void, Uniform1f, (GLint, GLfloat))                                                        \
  X(void, Uniform2f, (GLint, GLfloat, GLfloat))                                               \
  X(void, Uniform3f, (GLint, GLfloat, GLfloat, GLfloat))                                      \
  X(void, Uniform4f, (GLint, GLfloat, GLfloat, GLfloat, GLfloat))                             \
  X(void, GenVertexArrays, (GLsizei, GLuint*))                                                \
  X(void, DeleteVertexArrays, (GLsizei, const GLuint*))                                       \
  X(void, BindVertexArray, (GLuint))                                                          \
  X(void, GenBuffers, (GLsizei, GLuint*))                                                     \
  X(void, DeleteBuffers, (GLsizei, const GLuint*))                                            \
  X(void, BindBuffer, (GLenum, GLuint))                                                       \
  X(void, BufferData, (GLenum, GLsizeiptr, const void*, GLenum))                              \
  X(void, VertexAttribPointer, (GLuint, GLint, GLenum, GLboolean, GLsizei, const void*))      \
  X(void, EnableVertexAttribArray, (GLuint))                                                  \
  X(void, DrawArrays, (GLenum, GLint, GLsizei))                                               \
  X(void, GenTextures, (GLsizei, GLuint*))                                                    \
  X(void, DeleteTextures, (GLsizei, const GLuint*))                                           \
  X(void, BindTexture, (GLenum, GLuint))                                                      \
  X(void, ActiveTexture, (GLenum))                                                            \
  X(void, TexParameteri, (GLenum, GLenum, GLint))                                             \
  X(void, TexImage2D,                                                                         \
    (GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void*))             \
  X(void, TexSubImage2D,                                                                      \
    (GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, const void*))

struct Functions {
#define MOTIONLAB_GL_MEMBER(ret, name, args) ret(*name) args = nullptr;
  MOTIONLAB_GL_FUNCTIONS(MOTIONLAB_GL_MEMBER)
#undef MOTIONLAB_GL_MEMBER
};

using ProcLoader = void* (*)(const char* name, void* user);

// Fills every entry; returns the name of the first function that could not
// be found, or an empty string on success.
std::string load_functions(Functions& f, ProcLoader loader, void* user);

}  // namespace gl
}  // namespace render
}  // namespace motionlab
