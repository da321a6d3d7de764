#pragma once
// Shared by the Game rendering tests: a Mesa context (llvmpipe, the goldens' driver; softpipe
// under GALLIUM_DRIVER=softpipe), a renderer at 640x360 and the default TutorialGame scene driven
// to a known state.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "GameLoop.h"
#include "GameTechRenderer.h"
#include "Rendering/RenderingTestSupport.h"
#include "TutorialGame.h"

namespace GameRenderTestSupport {
    constexpr int Width = 640;
    constexpr int Height = 360;

    // egl-surfaceless, else osmesa: null with `why` when neither starts.
    inline std::unique_ptr<NCL::Rendering::HeadlessContext> CreateMesaContext(std::string& why) {
        std::string first;
        auto ctx = RenderingTestSupport::TryCreate("egl-surfaceless", first);
        if (!ctx) {
            ctx = RenderingTestSupport::TryCreate("osmesa", why);
            why = "egl-surfaceless: " + first + "; osmesa: " + why;
        }
        return ctx;
    }

    // The renderer's 4x MSAA where the driver has it, else none (softpipe: GL_MAX_SAMPLES is 1).
    inline int MsaaSamples(const NCL::Rendering::HeadlessContext& ctx) {
        GLint maxSamples = 0;
        ctx.GL().glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        return maxSamples >= 4 ? 4 : 1;
    }

    inline NCL::Rendering::Status CreateRenderer(NCL::Rendering::HeadlessContext& ctx,
                                                 std::unique_ptr<NCL::CSC8503::GameTechRenderer>& out,
                                                 int width = Width, int height = Height) {
        NCL::CSC8503::GameTechRendererOptions options;
        options.width = width;
        options.height = height;
        options.floorLayer = NCL::CSC8503::GameLayer::Floor;
        options.samples = MsaaSamples(ctx);
        return NCL::CSC8503::GameTechRenderer::Create(ctx, options, out);
    }

    // Starts a run of `game` (a GameLoop, so Debug starts empty), enters select mode and
    // left-clicks `pixel` (two frames of the window Width x Height). The click frame's Debug lines
    // and text stay, as a loop leaves them for drawing.
    inline void Click(NCL::CSC8503::TutorialGame& game, const NCL::Maths::Vector2& pixel) {
        NCL::CSC8503::GameLoop loop(game, NCL::Maths::Vector2(static_cast<float>(Width), static_cast<float>(Height)));
        NCL::InputState input;
        input.keyboard.SetKeyState(NCL::KeyboardKeys::Q, true);
        loop.Step(1.0f / 60.0f, input);
        input.UpdateFrameState();
        input.keyboard.SetKeyState(NCL::KeyboardKeys::Q, false);
        input.mouse.SetAbsolutePosition(pixel);
        input.mouse.SetButtonState(NCL::MouseButtons::LEFT, true);
        loop.Step(1.0f / 60.0f, input);
    }
}

// Inside a TEST body: `ctx` and `renderer` ready at 640x360, or the test skips (fails when
// NCL_TEST_REQUIRE_GL names egl-surfaceless or osmesa).
#define NCL_GAME_RENDERER_OR_SKIP(ctx, renderer)                                                       \
    std::string ctx##Why;                                                                              \
    auto ctx = GameRenderTestSupport::CreateMesaContext(ctx##Why);                                     \
    if (!ctx) {                                                                                        \
        if (RenderingTestSupport::BackendRequired("egl-surfaceless") ||                                \
            RenderingTestSupport::BackendRequired("osmesa")) {                                         \
            FAIL() << "no Mesa context: " << ctx##Why;                                                 \
        }                                                                                              \
        GTEST_SKIP() << "no Mesa context: " << ctx##Why;                                               \
    }                                                                                                  \
    std::unique_ptr<NCL::CSC8503::GameTechRenderer> renderer;                                          \
    {                                                                                                  \
        NCL::Rendering::Status created = GameRenderTestSupport::CreateRenderer(*ctx, renderer);        \
        ASSERT_TRUE(created.IsOk()) << created.Message();                                              \
    }
