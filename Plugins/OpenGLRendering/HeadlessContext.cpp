#include "HeadlessContext.h"

#include <cstdlib>

#include "HeadlessBackends.h"

namespace NCL::Rendering {
    namespace {
        struct NamedBackend {
            GLBackend backend;
            std::string_view name;
        };
        constexpr NamedBackend kBackends[] = {
            {GLBackend::Auto, "auto"},
            {GLBackend::EGLDevice, "egl-device"},
            {GLBackend::EGLSurfaceless, "egl-surfaceless"},
            {GLBackend::OSMesa, "osmesa"},
        };

        std::string GLString(const GLFunctions& gl, GLenum name) {
            const GLubyte* s = gl.glGetString(name);
            return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(null)");
        }

        std::unique_ptr<HeadlessContext> CreateOne(GLBackend backend, const HeadlessContextOptions& options,
                                                   std::string& why) {
            switch (backend) {
                case GLBackend::EGLDevice: return Backends::CreateEGLDeviceContext(options, why);
                case GLBackend::EGLSurfaceless: return Backends::CreateEGLSurfacelessContext(options, why);
                case GLBackend::OSMesa: return Backends::CreateOSMesaContext(options, why);
                case GLBackend::Auto: break;
            }
            why = "not a concrete backend";
            return nullptr;
        }
    }

    std::string_view BackendName(GLBackend backend) {
        for (const NamedBackend& b : kBackends) {
            if (b.backend == backend) {
                return b.name;
            }
        }
        return "unknown";
    }

    std::optional<GLBackend> ParseBackendName(std::string_view name) {
        for (const NamedBackend& b : kBackends) {
            if (b.name == name) {
                return b.backend;
            }
        }
        return std::nullopt;
    }

    std::string_view BackendNameList() { return "auto|egl-device|egl-surfaceless|osmesa"; }

    Status ResolveBackend(std::string_view requested, const char* environment, GLBackend& out) {
        const std::string_view name = requested.empty() ? std::string_view("auto") : requested;
        const std::optional<GLBackend> parsed = ParseBackendName(name);
        if (!parsed) {
            return Status::Error("unknown GL backend '" + std::string(name) + "' (expected one of " +
                                 std::string(BackendNameList()) + ")");
        }
        if (*parsed != GLBackend::Auto || environment == nullptr || *environment == '\0') {
            out = *parsed;
            return Status::Ok();
        }
        const std::optional<GLBackend> fromEnvironment = ParseBackendName(environment);
        if (!fromEnvironment) {
            return Status::Error("NCL_GL='" + std::string(environment) + "' is not a GL backend (expected one of " +
                                 std::string(BackendNameList()) + ")");
        }
        out = *fromEnvironment;
        return Status::Ok();
    }

    std::string GLContextInfo::Describe() const {
        std::string line = std::string(BackendName(backend)) + ": " + renderer + " (" + vendor + "), OpenGL " +
                           version + ", GLSL " + shadingLanguage;
        if (!detail.empty()) {
            line += " [" + detail + "]";
        }
        return line;
    }

    Status HeadlessContext::FinishCreation(GLBackend backend, std::string detail, GLProcResolver resolve, void* user) {
        if (Status loaded = gl.Load(resolve, user); !loaded) {
            return loaded;
        }
        info.backend = backend;
        info.detail = std::move(detail);
        info.vendor = GLString(gl, GL_VENDOR);
        info.renderer = GLString(gl, GL_RENDERER);
        info.version = GLString(gl, GL_VERSION);
        info.shadingLanguage = GLString(gl, GL_SHADING_LANGUAGE_VERSION);
        gl.glGetIntegerv(GL_MAJOR_VERSION, &info.major);
        gl.glGetIntegerv(GL_MINOR_VERSION, &info.minor);
        if (info.major * 10 + info.minor < 33) {
            return Status::Error("OpenGL " + info.version + " is older than 3.3 (renderer " + info.renderer + ")");
        }
        return Status::Ok();
    }

    HeadlessContextResult CreateHeadlessContext(std::string_view backendName, const HeadlessContextOptions& options) {
        return CreateHeadlessContext(backendName, std::getenv("NCL_GL"), options);
    }

    HeadlessContextResult CreateHeadlessContext(std::string_view backendName, const char* environment,
                                                const HeadlessContextOptions& options) {
        HeadlessContextResult result;
        GLBackend backend = GLBackend::Auto;
        if (Status resolved = ResolveBackend(backendName, environment, backend); !resolved) {
            result.status = resolved;
            return result;
        }
        const bool fromEnvironment = (backendName.empty() || backendName == "auto") && environment && *environment;

        std::string tried;
        const GLBackend autoOrder[] = {GLBackend::EGLDevice, GLBackend::EGLSurfaceless, GLBackend::OSMesa};
        for (GLBackend candidate : autoOrder) {
            if (backend != GLBackend::Auto && backend != candidate) {
                continue;
            }
            std::string why;
            result.context = CreateOne(candidate, options, why);
            if (result.context) {
                return result;
            }
            tried += "\n  " + std::string(BackendName(candidate)) + ": " + why;
        }
        std::string chosen = std::string(BackendName(backend));
        if (fromEnvironment) {
            chosen += ", from NCL_GL";
        }
        result.status = Status::Error("no OpenGL 3.3 core context (backend " + chosen + "); tried:" + tried);
        return result;
    }
}
