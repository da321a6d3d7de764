// The two EGL backends: EGL_EXT_platform_device and EGL_MESA_platform_surfaceless.
// libEGL.so.1 is opened with dlopen; core entry points come from dlsym, extension entry points
// from eglGetProcAddress. EGL headers are used for types and enums only.
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "HeadlessBackends.h"
#include "HeadlessContext.h"
#include "SharedLibrary.h"

namespace NCL::Rendering::Backends {
    namespace {
        struct EGLApi {
            PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
            PFNEGLGETERRORPROC GetError = nullptr;
            PFNEGLQUERYSTRINGPROC QueryString = nullptr;
            PFNEGLINITIALIZEPROC Initialize = nullptr;
            PFNEGLTERMINATEPROC Terminate = nullptr;
            PFNEGLBINDAPIPROC BindAPI = nullptr;
            PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
            PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
            PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
            PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
            PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface = nullptr;
            PFNEGLDESTROYSURFACEPROC DestroySurface = nullptr;
            PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;
            PFNEGLQUERYDEVICESEXTPROC QueryDevicesEXT = nullptr;
            PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceStringEXT = nullptr;
        };

        // The library stays loaded for the life of the process (SharedLibrary.h).
        bool LoadEGL(const std::string& library, EGLApi& egl, std::string& why) {
            SharedLibrary lib;
            if (!lib.Open(library, why)) {
                return false;
            }
            lib.Resolve(egl.GetProcAddress, "eglGetProcAddress");
            lib.Resolve(egl.GetError, "eglGetError");
            lib.Resolve(egl.QueryString, "eglQueryString");
            lib.Resolve(egl.Initialize, "eglInitialize");
            lib.Resolve(egl.Terminate, "eglTerminate");
            lib.Resolve(egl.BindAPI, "eglBindAPI");
            lib.Resolve(egl.ChooseConfig, "eglChooseConfig");
            lib.Resolve(egl.CreateContext, "eglCreateContext");
            lib.Resolve(egl.DestroyContext, "eglDestroyContext");
            lib.Resolve(egl.MakeCurrent, "eglMakeCurrent");
            lib.Resolve(egl.CreatePbufferSurface, "eglCreatePbufferSurface");
            lib.Resolve(egl.DestroySurface, "eglDestroySurface");
            if (!lib.Missing().empty()) {
                why = library + " lacks " + lib.Missing();
                return false;
            }
            egl.GetPlatformDisplayEXT =
                reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl.GetProcAddress("eglGetPlatformDisplayEXT"));
            egl.QueryDevicesEXT = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl.GetProcAddress("eglQueryDevicesEXT"));
            egl.QueryDeviceStringEXT =
                reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(egl.GetProcAddress("eglQueryDeviceStringEXT"));
            return true;
        }

        bool HasExtension(const char* list, std::string_view name) {
            if (!list) {
                return false;
            }
            std::string_view all(list);
            size_t start = 0;
            while (start < all.size()) {
                size_t end = all.find(' ', start);
                if (end == std::string_view::npos) {
                    end = all.size();
                }
                if (all.substr(start, end - start) == name) {
                    return true;
                }
                start = end + 1;
            }
            return false;
        }

        std::string ErrorName(EGLint error) {
            switch (error) {
                case EGL_SUCCESS: return "EGL_SUCCESS";
                case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
                case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
                case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
                case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
                case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
                case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
                case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
                case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
                case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
                case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
                case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
                case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
                case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
                case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
                default: {
                    char text[32];
                    std::snprintf(text, sizeof text, "EGL error 0x%04X", static_cast<unsigned>(error));
                    return text;
                }
            }
        }

        // eglTerminate ends every context on a display, and a display is shared by everything in
        // the process that opens the same platform and device; so count the users of each.
        std::mutex displayMutex;
        std::map<EGLDisplay, int> displayUsers;

        void AcquireDisplay(EGLDisplay display) {
            std::lock_guard lock(displayMutex);
            ++displayUsers[display];
        }

        void ReleaseDisplay(const EGLApi& egl, EGLDisplay display) {
            std::lock_guard lock(displayMutex);
            auto it = displayUsers.find(display);
            if (it != displayUsers.end() && --it->second == 0) {
                displayUsers.erase(it);
                egl.Terminate(display);
            }
        }

        class EGLHeadlessContext final : public HeadlessContext {
        public:
            EGLHeadlessContext(const EGLApi& egl, EGLDisplay display) : egl(egl), display(display) {
                AcquireDisplay(display);
            }

            ~EGLHeadlessContext() override {
                if (context != EGL_NO_CONTEXT) {
                    egl.MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
                    egl.DestroyContext(display, context);
                }
                if (surface != EGL_NO_SURFACE) {
                    egl.DestroySurface(display, surface);
                }
                ReleaseDisplay(egl, display);
            }

            // Creates the context and makes it current; `why` says what failed.
            bool Create(GLBackend backend, std::string detail, std::string& why) {
                const char* extensions = egl.QueryString(display, EGL_EXTENSIONS);
                if (!egl.BindAPI(EGL_OPENGL_API)) {
                    why = "eglBindAPI(EGL_OPENGL_API) failed: " + ErrorName(egl.GetError());
                    return false;
                }
                const bool surfaceless = HasExtension(extensions, "EGL_KHR_surfaceless_context");
                EGLConfig config = EGL_NO_CONFIG_KHR;
                if (!surfaceless || !HasExtension(extensions, "EGL_KHR_no_config_context")) {
                    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,  EGL_RENDERABLE_TYPE,
                                                    EGL_OPENGL_BIT,   EGL_RED_SIZE,     8,
                                                    EGL_GREEN_SIZE,   8,                EGL_BLUE_SIZE,
                                                    8,                EGL_ALPHA_SIZE,   8,
                                                    EGL_NONE};
                    EGLint count = 0;
                    if (!egl.ChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) {
                        why = "no EGL config for desktop OpenGL with a pbuffer";
                        return false;
                    }
                }
                for (const GLVersion& v : kRequestedVersions) {
                    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,       v.major,
                                                     EGL_CONTEXT_MINOR_VERSION,       v.minor,
                                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                                     EGL_NONE};
                    context = egl.CreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
                    if (context != EGL_NO_CONTEXT) {
                        break;
                    }
                }
                if (context == EGL_NO_CONTEXT) {
                    why = std::string("eglCreateContext failed for ") + kRequestedVersionList + ": " +
                          ErrorName(egl.GetError());
                    return false;
                }
                if (!surfaceless) {
                    const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
                    surface = egl.CreatePbufferSurface(display, config, pbufferAttribs);
                    if (surface == EGL_NO_SURFACE) {
                        why = "eglCreatePbufferSurface failed: " + ErrorName(egl.GetError());
                        return false;
                    }
                }
                if (Status current = MakeCurrent(); !current) {
                    why = current.Message();
                    return false;
                }
                Status finished = FinishCreation(
                    backend, std::move(detail),
                    [](const char* name, void* user) -> void* {
                        return reinterpret_cast<void*>(static_cast<EGLApi*>(user)->GetProcAddress(name));
                    },
                    &egl);
                if (!finished) {
                    why = finished.Message();
                    return false;
                }
                return true;
            }

            Status MakeCurrent() override {
                if (!egl.MakeCurrent(display, surface, surface, context)) {
                    return Status::Error("eglMakeCurrent failed: " + ErrorName(egl.GetError()));
                }
                return Status::Ok();
            }

            void ReleaseCurrent() override { egl.MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

        private:
            EGLApi egl;
            EGLDisplay display = EGL_NO_DISPLAY;
            EGLContext context = EGL_NO_CONTEXT;
            EGLSurface surface = EGL_NO_SURFACE;
        };

        std::unique_ptr<HeadlessContext> CreateOnDisplay(const EGLApi& egl, EGLDisplay display, GLBackend backend,
                                                         std::string detail, std::string& why) {
            if (display == EGL_NO_DISPLAY) {
                why = "eglGetPlatformDisplayEXT failed: " + ErrorName(egl.GetError());
                return nullptr;
            }
            EGLint major = 0;
            EGLint minor = 0;
            if (!egl.Initialize(display, &major, &minor)) {
                why = "eglInitialize failed: " + ErrorName(egl.GetError());
                return nullptr;
            }
            auto context = std::make_unique<EGLHeadlessContext>(egl, display);
            if (!context->Create(backend, std::move(detail), why)) {
                return nullptr;
            }
            return context;
        }

        bool LoadWithPlatform(const HeadlessContextOptions& options, const char* platformExtension, EGLApi& egl,
                              std::string& why) {
            if (!LoadEGL(options.eglLibrary, egl, why)) {
                return false;
            }
            const char* clientExtensions = egl.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
            if (!egl.GetPlatformDisplayEXT || !HasExtension(clientExtensions, "EGL_EXT_platform_base")) {
                why = options.eglLibrary + " lacks EGL_EXT_platform_base";
                return false;
            }
            if (!HasExtension(clientExtensions, platformExtension)) {
                why = options.eglLibrary + " lacks " + platformExtension;
                return false;
            }
            return true;
        }
    }

    std::unique_ptr<HeadlessContext> CreateEGLSurfacelessContext(const HeadlessContextOptions& options, std::string& why) {
        EGLApi egl;
        if (!LoadWithPlatform(options, "EGL_MESA_platform_surfaceless", egl, why)) {
            return nullptr;
        }
        EGLDisplay display = egl.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        return CreateOnDisplay(egl, display, GLBackend::EGLSurfaceless, "", why);
    }

    std::unique_ptr<HeadlessContext> CreateEGLDeviceContext(const HeadlessContextOptions& options, std::string& why) {
        EGLApi egl;
        if (!LoadWithPlatform(options, "EGL_EXT_platform_device", egl, why)) {
            return nullptr;
        }
        if (!egl.QueryDevicesEXT || !egl.QueryDeviceStringEXT) {
            why = options.eglLibrary + " lacks EGL_EXT_device_enumeration";
            return nullptr;
        }
        EGLint count = 0;
        if (!egl.QueryDevicesEXT(0, nullptr, &count) || count < 1) {
            why = "no EGL devices";
            return nullptr;
        }
        std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
        if (!egl.QueryDevicesEXT(count, devices.data(), &count)) {
            why = "eglQueryDevicesEXT failed: " + ErrorName(egl.GetError());
            return nullptr;
        }
        devices.resize(static_cast<size_t>(count));

        struct Candidate {
            int index;
            bool software;
            std::string name;
        };
        std::vector<Candidate> hardware;
        std::vector<Candidate> software;
        for (int i = 0; i < count; ++i) {
            const char* extensions = egl.QueryDeviceStringEXT(devices[static_cast<size_t>(i)], EGL_EXTENSIONS);
            Candidate c{i, HasExtension(extensions, "EGL_MESA_device_software"), ""};
            if (HasExtension(extensions, "EGL_EXT_device_drm_render_node")) {
                const char* node = egl.QueryDeviceStringEXT(devices[static_cast<size_t>(i)], EGL_DRM_RENDER_NODE_FILE_EXT);
                c.name = node ? node : "";
            }
            if (c.name.empty() && HasExtension(extensions, "EGL_EXT_device_drm")) {
                const char* file = egl.QueryDeviceStringEXT(devices[static_cast<size_t>(i)], EGL_DRM_DEVICE_FILE_EXT);
                c.name = file ? file : "";
            }
            if (c.software) {
                c.name = "software";
            }
            (c.software ? software : hardware).push_back(c);
        }
        // Hardware first in enumeration order; a software device only when no hardware one works.
        std::vector<Candidate> order = hardware;
        order.insert(order.end(), software.begin(), software.end());
        std::string failures;
        for (const Candidate& c : order) {
            std::string detail = "EGL device " + std::to_string(c.index) + " of " + std::to_string(count);
            if (!c.name.empty()) {
                detail += " (" + c.name + ")";
            }
            EGLDisplay display = egl.GetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT,
                                                           devices[static_cast<size_t>(c.index)], nullptr);
            std::string deviceWhy;
            if (auto context = CreateOnDisplay(egl, display, GLBackend::EGLDevice, detail, deviceWhy)) {
                return context;
            }
            failures += (failures.empty() ? "" : "; ") + detail + ": " + deviceWhy;
        }
        why = failures;
        return nullptr;
    }
}
