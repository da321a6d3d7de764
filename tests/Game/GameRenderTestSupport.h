#pragma once
// Shared by the Game rendering tests: a context on Mesa's llvmpipe (the driver the goldens were
// made with), a renderer at 640x360 and the default TutorialGame scene driven to a known state.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "Debug.h"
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

    inline NCL::Rendering::Status CreateRenderer(NCL::Rendering::HeadlessContext& ctx,
                                                 std::unique_ptr<NCL::CSC8503::GameTechRenderer>& out,
                                                 int width = Width, int height = Height) {
        NCL::CSC8503::GameTechRendererOptions options;
        options.width = width;
        options.height = height;
        return NCL::CSC8503::GameTechRenderer::Create(ctx, options, out);
    }

    // One frame of the game with `setup` applied to the input first; the input's frame state is
    // advanced afterwards, as a game loop does.
    template <typename F>
    void Step(NCL::CSC8503::TutorialGame& game, NCL::InputState& input, F&& setup, int width = Width, int height = Height) {
        setup(input);
        game.UpdateGame(1.0f / 60.0f, input, NCL::Maths::Vector2(static_cast<float>(width), static_cast<float>(height)));
    }

    // Enters select mode and left-clicks `pixel` (two frames). Debug text of the last frame stays.
    inline void Click(NCL::CSC8503::TutorialGame& game, const NCL::Maths::Vector2& pixel) {
        NCL::InputState input;
        Step(game, input, [](NCL::InputState& in) { in.keyboard.SetKeyState(NCL::KeyboardKeys::Q, true); });
        NCL::Debug::UpdateRenderables(1.0f / 60.0f);
        input.UpdateFrameState();
        Step(game, input, [&](NCL::InputState& in) {
            in.keyboard.SetKeyState(NCL::KeyboardKeys::Q, false);
            in.mouse.SetAbsolutePosition(pixel);
            in.mouse.SetButtonState(NCL::MouseButtons::LEFT, true);
        });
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
