#pragma once
// The GL entry points this renderer uses, one X-macro table loaded through the context's
// GetProcAddress; no GL symbol is linked. Add a function with one X(...) line (gl.glClear(...));
// loading fails naming a missing one. Optional entries may stay null: test before calling.
#ifdef GL_GLEXT_PROTOTYPES
#undef GL_GLEXT_PROTOTYPES
#endif
#include <GL/glcorearb.h>

#include "Status.h"

// X(type, name): OpenGL 3.3 core, required.
#define NCL_GL_REQUIRED_FUNCTIONS(X)                                  \
    /* state, queries, errors (1.0 - 1.5) */                          \
    X(PFNGLGETERRORPROC, glGetError)                                  \
    X(PFNGLGETSTRINGPROC, glGetString)                                \
    X(PFNGLGETSTRINGIPROC, glGetStringi)                              \
    X(PFNGLGETINTEGERVPROC, glGetIntegerv)                            \
    X(PFNGLGETFLOATVPROC, glGetFloatv)                                \
    X(PFNGLENABLEPROC, glEnable)                                      \
    X(PFNGLDISABLEPROC, glDisable)                                    \
    X(PFNGLVIEWPORTPROC, glViewport)                                  \
    X(PFNGLSCISSORPROC, glScissor)                                    \
    X(PFNGLCLEARPROC, glClear)                                        \
    X(PFNGLCLEARCOLORPROC, glClearColor)                              \
    X(PFNGLCLEARDEPTHPROC, glClearDepth)                              \
    X(PFNGLCOLORMASKPROC, glColorMask)                                \
    X(PFNGLDEPTHFUNCPROC, glDepthFunc)                                \
    X(PFNGLDEPTHMASKPROC, glDepthMask)                                \
    X(PFNGLBLENDFUNCPROC, glBlendFunc)                                \
    X(PFNGLBLENDFUNCSEPARATEPROC, glBlendFuncSeparate)                \
    X(PFNGLCULLFACEPROC, glCullFace)                                  \
    X(PFNGLFRONTFACEPROC, glFrontFace)                                \
    X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset)                        \
    X(PFNGLPIXELSTOREIPROC, glPixelStorei)                            \
    X(PFNGLREADPIXELSPROC, glReadPixels)                              \
    X(PFNGLREADBUFFERPROC, glReadBuffer)                              \
    X(PFNGLDRAWBUFFERPROC, glDrawBuffer)                              \
    X(PFNGLDRAWBUFFERSPROC, glDrawBuffers)                            \
    X(PFNGLFINISHPROC, glFinish)                                      \
    X(PFNGLFLUSHPROC, glFlush)                                        \
    /* textures */                                                    \
    X(PFNGLGENTEXTURESPROC, glGenTextures)                            \
    X(PFNGLDELETETEXTURESPROC, glDeleteTextures)                      \
    X(PFNGLBINDTEXTUREPROC, glBindTexture)                            \
    X(PFNGLACTIVETEXTUREPROC, glActiveTexture)                        \
    X(PFNGLTEXIMAGE2DPROC, glTexImage2D)                              \
    X(PFNGLTEXSUBIMAGE2DPROC, glTexSubImage2D)                        \
    X(PFNGLTEXPARAMETERIPROC, glTexParameteri)                        \
    X(PFNGLTEXPARAMETERFVPROC, glTexParameterfv)                      \
    X(PFNGLGENERATEMIPMAPPROC, glGenerateMipmap)                      \
    /* buffers and vertex arrays */                                   \
    X(PFNGLGENBUFFERSPROC, glGenBuffers)                              \
    X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                        \
    X(PFNGLBINDBUFFERPROC, glBindBuffer)                              \
    X(PFNGLBUFFERDATAPROC, glBufferData)                              \
    X(PFNGLBUFFERSUBDATAPROC, glBufferSubData)                        \
    X(PFNGLMAPBUFFERRANGEPROC, glMapBufferRange)                      \
    X(PFNGLUNMAPBUFFERPROC, glUnmapBuffer)                            \
    X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                    \
    X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)              \
    X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                    \
    X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)            \
    X(PFNGLVERTEXATTRIBIPOINTERPROC, glVertexAttribIPointer)          \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)    \
    X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, glDisableVertexAttribArray)  \
    X(PFNGLDRAWARRAYSPROC, glDrawArrays)                              \
    X(PFNGLDRAWELEMENTSPROC, glDrawElements)                          \
    X(PFNGLDRAWARRAYSINSTANCEDPROC, glDrawArraysInstanced)            \
    X(PFNGLDRAWELEMENTSINSTANCEDPROC, glDrawElementsInstanced)        \
    /* shaders and programs (2.0) */                                  \
    X(PFNGLCREATESHADERPROC, glCreateShader)                          \
    X(PFNGLSHADERSOURCEPROC, glShaderSource)                          \
    X(PFNGLCOMPILESHADERPROC, glCompileShader)                        \
    X(PFNGLGETSHADERIVPROC, glGetShaderiv)                            \
    X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                  \
    X(PFNGLDELETESHADERPROC, glDeleteShader)                          \
    X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                        \
    X(PFNGLATTACHSHADERPROC, glAttachShader)                          \
    X(PFNGLDETACHSHADERPROC, glDetachShader)                          \
    X(PFNGLLINKPROGRAMPROC, glLinkProgram)                            \
    X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                          \
    X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                \
    X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                        \
    X(PFNGLUSEPROGRAMPROC, glUseProgram)                              \
    X(PFNGLBINDATTRIBLOCATIONPROC, glBindAttribLocation)              \
    X(PFNGLBINDFRAGDATALOCATIONPROC, glBindFragDataLocation)          \
    X(PFNGLGETATTRIBLOCATIONPROC, glGetAttribLocation)                \
    X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)              \
    X(PFNGLUNIFORM1IPROC, glUniform1i)                                \
    X(PFNGLUNIFORM1FPROC, glUniform1f)                                \
    X(PFNGLUNIFORM2FVPROC, glUniform2fv)                              \
    X(PFNGLUNIFORM3FVPROC, glUniform3fv)                              \
    X(PFNGLUNIFORM4FVPROC, glUniform4fv)                              \
    X(PFNGLUNIFORMMATRIX3FVPROC, glUniformMatrix3fv)                  \
    X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv)                  \
    /* framebuffer objects (3.0) */                                   \
    X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                    \
    X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)              \
    X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                    \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D)          \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)    \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)      \
    X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                  \
    X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)            \
    X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                  \
    X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)            \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample) \
    X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer)

// X(type, name): newer than 3.3 or an extension; null when the driver lacks it.
#define NCL_GL_OPTIONAL_FUNCTIONS(X)                                  \
    X(PFNGLDEBUGMESSAGECALLBACKPROC, glDebugMessageCallback)          \
    X(PFNGLOBJECTLABELPROC, glObjectLabel)

namespace NCL::Rendering {
    // Resolves one GL function by name; returns null when it is unknown. `user` is passed through.
    using GLProcResolver = void* (*)(const char* name, void* user);

    struct GLFunctions {
#define NCL_GL_DECLARE_MEMBER(type, name) type name = nullptr;
        NCL_GL_REQUIRED_FUNCTIONS(NCL_GL_DECLARE_MEMBER)
        NCL_GL_OPTIONAL_FUNCTIONS(NCL_GL_DECLARE_MEMBER)
#undef NCL_GL_DECLARE_MEMBER

        // Fills every entry through `resolve`. Fails, naming every missing required function
        // ("missing GL functions: glBlitFramebuffer, glGetStringi"), when any resolves to null;
        // the table is then left partly filled and must not be used.
        Status Load(GLProcResolver resolve, void* user);

        // The number of required entries (for tests and diagnostics).
        static int RequiredCount();
    };
}
