#pragma once
// Internal to the plugin: the three backend factories behind CreateHeadlessContext
// (HeadlessContext.cpp), each defined in its backend's file, which includes HeadlessContext.h.
#include <memory>
#include <string>

namespace NCL::Rendering {
    class HeadlessContext;
    struct HeadlessContextOptions;
}

namespace NCL::Rendering::Backends {
    // Each returns a context that is current on the calling thread, or null with `why` set to a
    // short reason (no trailing newline) that the caller prefixes with the backend's name.
    std::unique_ptr<HeadlessContext> CreateEGLDeviceContext(const HeadlessContextOptions& options, std::string& why);
    std::unique_ptr<HeadlessContext> CreateEGLSurfacelessContext(const HeadlessContextOptions& options, std::string& why);
    std::unique_ptr<HeadlessContext> CreateOSMesaContext(const HeadlessContextOptions& options, std::string& why);

    // The core-profile versions every backend asks for, best first.
    struct GLVersion { int major; int minor; };
    inline constexpr GLVersion kRequestedVersions[] = {{4, 5}, {4, 3}, {4, 1}, {3, 3}};
    inline constexpr const char* kRequestedVersionList = "4.5, 4.3, 4.1 and 3.3 core";
}
