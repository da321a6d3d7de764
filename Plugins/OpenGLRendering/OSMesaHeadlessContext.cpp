// The osmesa backend: Mesa's off-screen library opened with dlopen. <GL/osmesa.h> is not included
// (it pulls in the legacy <GL/gl.h>, which clashes with <GL/glcorearb.h>); the few names needed
// are declared here with the values of osmesa.h (Mesa 11.2 and later, a stable ABI).

#include <string>

#include "HeadlessBackends.h"
#include "HeadlessContext.h"
#include "SharedLibrary.h"

namespace NCL::Rendering::Backends {
    namespace {
        struct OSMesaContextRecord;
        using OSMesaContextHandle = OSMesaContextRecord*;
        using OSMesaProc = void (*)();

        constexpr int OSMESA_FORMAT = 0x22;
        constexpr int OSMESA_DEPTH_BITS = 0x30;
        constexpr int OSMESA_STENCIL_BITS = 0x31;
        constexpr int OSMESA_ACCUM_BITS = 0x32;
        constexpr int OSMESA_PROFILE = 0x33;
        constexpr int OSMESA_CORE_PROFILE = 0x34;
        constexpr int OSMESA_CONTEXT_MAJOR_VERSION = 0x36;
        constexpr int OSMESA_CONTEXT_MINOR_VERSION = 0x37;
        constexpr int OSMESA_RGBA = GL_RGBA;

        struct OSMesaApi {
            OSMesaContextHandle (*CreateContextAttribs)(const int* attribList, OSMesaContextHandle share) = nullptr;
            void (*DestroyContext)(OSMesaContextHandle context) = nullptr;
            GLboolean (*MakeCurrent)(OSMesaContextHandle context, void* buffer, GLenum type, GLsizei width,
                                     GLsizei height) = nullptr;
            OSMesaProc (*GetProcAddress)(const char* name) = nullptr;
        };

        // The library stays loaded for the life of the process (SharedLibrary.h).
        bool LoadOSMesa(const std::string& library, OSMesaApi& api, std::string& why) {
            SharedLibrary lib;
            if (!lib.Open(library, why)) {
                return false;
            }
            lib.Resolve(api.CreateContextAttribs, "OSMesaCreateContextAttribs");
            lib.Resolve(api.DestroyContext, "OSMesaDestroyContext");
            lib.Resolve(api.MakeCurrent, "OSMesaMakeCurrent");
            lib.Resolve(api.GetProcAddress, "OSMesaGetProcAddress");
            if (!lib.Missing().empty()) {
                why = library + " lacks " + lib.Missing() + " (Mesa 11.2 or later is needed)";
                return false;
            }
            return true;
        }

        class OSMesaHeadlessContext final : public HeadlessContext {
        public:
            explicit OSMesaHeadlessContext(const OSMesaApi& api) : api(api) {}

            ~OSMesaHeadlessContext() override {
                if (context) {
                    ReleaseCurrent();
                    api.DestroyContext(context);
                }
            }

            bool Create(std::string& why) {
                // No depth, stencil or accumulation in the 1x1 default buffer: all drawing goes
                // into a framebuffer object.
                for (const GLVersion& v : kRequestedVersions) {
                    const int attribs[] = {OSMESA_FORMAT,
                                           OSMESA_RGBA,
                                           OSMESA_DEPTH_BITS,
                                           0,
                                           OSMESA_STENCIL_BITS,
                                           0,
                                           OSMESA_ACCUM_BITS,
                                           0,
                                           OSMESA_PROFILE,
                                           OSMESA_CORE_PROFILE,
                                           OSMESA_CONTEXT_MAJOR_VERSION,
                                           v.major,
                                           OSMESA_CONTEXT_MINOR_VERSION,
                                           v.minor,
                                           0};
                    context = api.CreateContextAttribs(attribs, nullptr);
                    if (context) {
                        break;
                    }
                }
                if (!context) {
                    why = std::string("OSMesaCreateContextAttribs failed for ") + kRequestedVersionList;
                    return false;
                }
                if (Status current = MakeCurrent(); !current) {
                    why = current.Message();
                    return false;
                }
                Status finished = FinishCreation(
                    GLBackend::OSMesa, "",
                    [](const char* name, void* user) -> void* {
                        return reinterpret_cast<void*>(static_cast<OSMesaApi*>(user)->GetProcAddress(name));
                    },
                    &api);
                if (!finished) {
                    why = finished.Message();
                    return false;
                }
                return true;
            }

            Status MakeCurrent() override {
                if (!api.MakeCurrent(context, pixel, GL_UNSIGNED_BYTE, 1, 1)) {
                    return Status::Error("OSMesaMakeCurrent failed");
                }
                return Status::Ok();
            }

            void ReleaseCurrent() override { api.MakeCurrent(nullptr, nullptr, 0, 0, 0); }

        private:
            OSMesaApi api;
            OSMesaContextHandle context = nullptr;
            unsigned char pixel[4] = {};  // the default framebuffer OSMesa insists on
        };
    }

    std::unique_ptr<HeadlessContext> CreateOSMesaContext(const HeadlessContextOptions& options, std::string& why) {
        OSMesaApi api;
        if (!LoadOSMesa(options.osmesaLibrary, api, why)) {
            return nullptr;
        }
        auto context = std::make_unique<OSMesaHeadlessContext>(api);
        if (!context->Create(why)) {
            return nullptr;
        }
        return context;
    }
}
