#pragma once
// Shared by the tests that run the demo in-process (RunDemo): paths to the test scripts and a
// fresh output folder under the build tree, a Mesa backend to run on (or a skip with the
// reason), stdout/stderr captured around a run, and a GL-free replay of a script through
// TutorialGame that counts the rays independently of the demo.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "DemoOptions.h"
#include "DemoRun.h"
#include "GameRenderTestSupport.h"
#include "HeadlessContext.h"
#include "ScriptRunner.h"
#include "TutorialGame.h"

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
        int code = -1;
        std::string out;
        std::string err;
    };

    inline RunResult Run(const NCL::CSC8503::DemoOptions& options) {
        RunResult r;
        NCL::Debug::Clear();  // Debug is process-wide: no lines left from an earlier run
        std::fflush(stdout);
        testing::internal::CaptureStdout();
        testing::internal::CaptureStderr();
        r.code = NCL::CSC8503::RunDemo(options);
        std::fflush(stdout);
        std::fflush(stderr);
        r.err = testing::internal::GetCapturedStderr();
        r.out = testing::internal::GetCapturedStdout();
        NCL::Debug::Clear();
        return r;
    }

    // Plays `script` through TutorialGame without GL, as the demo's loop does, and returns how
    // many rays the game cast (-1 when the script does not parse).
    inline long ReplayRayCount(const std::filesystem::path& script) {
        using namespace NCL::CSC8503;
        ScriptParseResult parsed = LoadScript(script.string());
        if (!parsed.Ok()) return -1;
        const NCL::Maths::Vector2 screen(float(parsed.script.windowWidth), float(parsed.script.windowHeight));
        TutorialGame game;
        ScriptRunner runner(std::move(parsed.script));
        NCL::InputState input;
        ScriptFrame frame;
        long rays = 0;
        NCL::Debug::Clear();
        while (runner.NextFrame(input, frame)) {
            for (const ScriptCommand* c : frame.before) {
                if (c->type == ScriptCommandType::Camera) {
                    game.GetWorld().GetMainCamera().SetPosition(c->position).SetPitch(c->pitch).SetYaw(c->yaw);
                }
            }
            game.UpdateGame(frame.dt, input, screen);
            rays += static_cast<long>(game.TakeRayEvents().size());
            NCL::Debug::UpdateRenderables(frame.dt);
        }
        NCL::Debug::Clear();
        return rays;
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
