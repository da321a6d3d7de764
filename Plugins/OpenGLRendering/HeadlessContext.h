#pragma once
// Off-screen OpenGL contexts without a window system: egl-device (hardware devices before a
// software one), egl-surfaceless, osmesa, or auto (the first of them that works). An explicit name
// wins; with "auto", a non-empty NCL_GL replaces it; an unknown name is an error listing the valid
// ones. The libraries are dlopen'ed, never linked. A context is core 4.5, else 4.3, 4.1 or 3.3
// (below is refused), created current on the calling thread; draw into an OffscreenFramebuffer.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "GLFunctions.h"
#include "Status.h"

namespace NCL::Rendering {
    enum class GLBackend { Auto, EGLDevice, EGLSurfaceless, OSMesa };

    // "auto", "egl-device", "egl-surfaceless", "osmesa".
    std::string_view BackendName(GLBackend backend);
    // The inverse of BackendName; nullopt for anything else (names are case-sensitive).
    std::optional<GLBackend> ParseBackendName(std::string_view name);
    // "auto|egl-device|egl-surfaceless|osmesa", for usage lines and error messages.
    std::string_view BackendNameList();

    // Applies the selection rule above. `requested` is the caller's name ("" means "auto");
    // `environment` is NCL_GL's value or null when unset. On success `out` is the backend to try
    // (possibly Auto); on failure the status names the bad value and where it came from.
    Status ResolveBackend(std::string_view requested, const char* environment, GLBackend& out);

    // What a created context turned out to be, for logs and for the user.
    struct GLContextInfo {
        GLBackend backend = GLBackend::Auto;  // the backend actually used, never Auto
        std::string detail;                   // e.g. "EGL device 1 of 2 (/dev/dri/renderD128)"
        std::string vendor;                   // GL_VENDOR
        std::string renderer;                 // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
        std::string version;                  // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
        std::string shadingLanguage;          // GL_SHADING_LANGUAGE_VERSION
        int major = 0;                        // GL_MAJOR_VERSION
        int minor = 0;                        // GL_MINOR_VERSION

        // One line: "osmesa: llvmpipe (LLVM 15.0.6, 256 bits) (Mesa), OpenGL 4.5 (Core Profile)
        // Mesa 22.3.6, GLSL 4.50" followed by " [detail]" when there is a detail.
        std::string Describe() const;
    };

    // Library names (or paths) the backends dlopen; change them to use a particular build.
    struct HeadlessContextOptions {
        std::string eglLibrary = "libEGL.so.1";
        std::string osmesaLibrary = "libOSMesa.so.8";
    };

    class HeadlessContext {
    public:
        HeadlessContext(const HeadlessContext&) = delete;
        HeadlessContext& operator=(const HeadlessContext&) = delete;
        virtual ~HeadlessContext() = default;

        // Binds this context to the calling thread, or releases whichever context of this
        // backend is bound. GL objects must be deleted while their context is current.
        virtual Status MakeCurrent() = 0;
        virtual void ReleaseCurrent() = 0;

        GLBackend Backend() const { return info.backend; }
        const GLContextInfo& Info() const { return info; }
        // The GL entry points of this context; valid while it is current.
        const GLFunctions& GL() const { return gl; }

    protected:
        HeadlessContext() = default;
        // Loads the GL table through `resolve` and fills `info`; called by a backend once its
        // context is current. Fails when a required function is missing or the version is < 3.3.
        Status FinishCreation(GLBackend backend, std::string detail, GLProcResolver resolve, void* user);

        GLFunctions gl;
        GLContextInfo info;
    };

    struct HeadlessContextResult {
        std::unique_ptr<HeadlessContext> context;  // null on failure
        Status status;                             // why, naming each backend tried
    };

    // Creates a context by the selection rule above, reading NCL_GL from the environment.
    // When nothing works the status reads, e.g.:
    //   no OpenGL 3.3 core context (backend auto); tried:
    //     egl-device: libEGL.so.1: cannot open shared object file: No such file or directory
    //     egl-surfaceless: ...
    //     osmesa: OSMesaCreateContextAttribs failed for 4.5, 4.3, 4.1 and 3.3 core
    HeadlessContextResult CreateHeadlessContext(std::string_view backendName,
                                                const HeadlessContextOptions& options = {});
    // As above with NCL_GL's value given explicitly (null: unset), for tests and embedders.
    HeadlessContextResult CreateHeadlessContext(std::string_view backendName, const char* environment,
                                                const HeadlessContextOptions& options);
}
