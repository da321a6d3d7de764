#pragma once
// Shared by the tests that run the demo in-process (RunDemo): paths to the test scripts and a
// fresh output folder under the build tree, a Mesa backend to run on (or a skip with the
// reason), and stdout/stderr captured around a run (RunDemo's GameLoop starts Debug empty).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "DemoOptions.h"
#include "DemoRun.h"
#include "GameRenderTestSupport.h"
#include "HeadlessContext.h"

namespace DemoSupport {
    inline std::filesystem::path Script(const std::string& name) {
        return std::filesystem::path(NCL_TEST_SCRIPT_DIR) / name;
    }

    // NCL_TEST_OUTPUT_DIR/demo-run/<name>, removed first so every run starts from nothing.
    inline std::filesystem::path FreshOutDir(const std::string& name) {
        const std::filesystem::path dir = std::filesystem::path(NCL_TEST_OUTPUT_DIR) / "demo-run" / name;
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
        return dir;
    }

    // The name of a Mesa backend that starts here (egl-surfaceless, else osmesa), or "" with `why`.
    // The context is only probed and closed again; RunDemo makes its own.
    inline std::string MesaBackend(std::string& why) {
        auto ctx = GameRenderTestSupport::CreateMesaContext(why);
        return ctx ? std::string(NCL::Rendering::BackendName(ctx->Backend())) : std::string();
    }

    struct RunResult {
        int code = -1;  // the exit status, ExitStatus(RunDemo(...))
        std::string out;
        std::string err;
    };

    inline RunResult Run(const NCL::CSC8503::DemoOptions& options) {
        RunResult r;
        std::fflush(stdout);
        testing::internal::CaptureStdout();
        testing::internal::CaptureStderr();
        r.code = NCL::CSC8503::ExitStatus(NCL::CSC8503::RunDemo(options));
        std::fflush(stdout);
        std::fflush(stderr);
        r.err = testing::internal::GetCapturedStderr();
        r.out = testing::internal::GetCapturedStdout();
        return r;
    }
}

// Inside a TEST body: `backend` names a Mesa backend, or the test skips (fails when
// NCL_TEST_REQUIRE_GL names egl-surfaceless or osmesa).
#define NCL_DEMO_BACKEND_OR_SKIP(backend)                                                      \
    std::string backend##Why;                                                                  \
    const std::string backend = DemoSupport::MesaBackend(backend##Why);                       \
    if (backend.empty()) {                                                                     \
        if (RenderingTestSupport::BackendRequired("egl-surfaceless") ||                        \
            RenderingTestSupport::BackendRequired("osmesa")) {                                 \
            FAIL() << "no Mesa context: " << backend##Why;                                     \
        }                                                                                      \
        GTEST_SKIP() << "no Mesa context: " << backend##Why;                                   \
    }
