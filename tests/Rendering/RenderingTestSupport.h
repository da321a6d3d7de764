#pragma once
// Shared by the rendering tests: creating a context for a backend or skipping with the reason.
//
// A backend that cannot start on this machine makes its tests skip, printing why. Set
// NCL_TEST_REQUIRE_GL to a comma-separated list of backends (e.g. "egl-surfaceless,osmesa", as CI
// does on Mesa) to make those fail instead of skipping.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "HeadlessContext.h"

namespace RenderingTestSupport {
    inline bool BackendRequired(std::string_view name) {
        const char* list = std::getenv("NCL_TEST_REQUIRE_GL");
        if (!list) {
            return false;
        }
        const std::string all = std::string(",") + list + ",";
        return all.find("," + std::string(name) + ",") != std::string::npos;
    }

    // Creates a context for `name` exactly (NCL_GL does not apply), or returns null with `why`.
    inline std::unique_ptr<NCL::Rendering::HeadlessContext> TryCreate(std::string_view name, std::string& why) {
        NCL::Rendering::HeadlessContextResult result = NCL::Rendering::CreateHeadlessContext(name, nullptr, {});
        why = result.status.Message();
        return std::move(result.context);
    }

    inline constexpr const char* kConcreteBackends[] = {"egl-device", "egl-surfaceless", "osmesa"};
}

// Inside a TEST body: `ctx` becomes a current context for `name`, or the test skips (fails when
// NCL_TEST_REQUIRE_GL names the backend).
#define NCL_CREATE_CONTEXT_OR_SKIP(ctx, name)                                                   \
    std::string ctx##Why;                                                                       \
    auto ctx = RenderingTestSupport::TryCreate(name, ctx##Why);                                 \
    if (!ctx) {                                                                                 \
        if (RenderingTestSupport::BackendRequired(name)) {                                      \
            FAIL() << "required backend " << (name) << " failed: " << ctx##Why;                 \
        }                                                                                       \
        GTEST_SKIP() << (name) << " unavailable here: " << ctx##Why;                            \
    }
