// Golden images: fixed scenes at 640x360 compared on decoded RGBA with tests/golden/*.png, by
// the scheme of GoldenCompare.h (exact hash, else a per-driver tolerance; diff images on failure;
// NCL_UPDATE_GOLDENS=1 rewrites the goldens).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "GameRenderTestSupport.h"
#include "GameLoop.h"
#include "GoldenCompare.h"
#include "ImageReader.h"
#include "PNGWriter.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

namespace GoldenImageTests {
    // Compares `actual` with tests/golden/<name>.png by the scheme of GoldenCompare.h.
    void ExpectMatchesGolden(const HeadlessContext& ctx, const Image& actual, const std::string& name) {
        GoldenCompare::ExpectMatchesGolden(ctx.Info().renderer, actual, name);
    }

    Image Render(GameTechRenderer& renderer, const GameWorld& world, const RenderFrameOptions& frame) {
        Image image;
        Status s = renderer.Render(world, frame);
        if (s) s = renderer.ReadPixels(image);
        EXPECT_TRUE(s.IsOk()) << s.Message();
        return image;
    }

    RenderFrameOptions SceneOnly() {
        RenderFrameOptions f;
        f.debugLines = false;
        f.debugText = false;
        return f;
    }
}

TEST(GoldenImage, DefaultScene) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), GoldenImageTests::SceneOnly()),
                                          "default_scene");
}

TEST(GoldenImage, SelectedObject) {
    // A left click on a cube in the front row: it turns green.
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    GameRenderTestSupport::Click(game, Vector2(406, 244));
    ASSERT_NE(game.GetSelectedObject(), nullptr);
    EXPECT_EQ(game.GetSelectedObject()->GetColour(), TutorialGame::SelectedColour);
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), GoldenImageTests::SceneOnly()),
                                          "selected_object");
}

TEST(GoldenImage, DebugRay) {
    // A yellow ray across the grid, a magenta one ending in a cube, and an axis cross.
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    GameLoop loop(game, Vector2(GameRenderTestSupport::Width, GameRenderTestSupport::Height));  // Debug empty
    Debug::DrawLine(Vector3(-20, 12, 40), Vector3(35, 10, -5), Debug::YELLOW, 3.0f);
    Debug::DrawLine(Vector3(-10, 10, 10), Vector3(0, 10, 0), Debug::MAGENTA);
    Debug::DrawAxisLines(Matrix4::Translation(Vector3(-8, 4, 30)), 6.0f);
    RenderFrameOptions f;
    f.debugText = false;
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), f), "debug_ray");
}

TEST(GoldenImage, Text) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    GameLoop loop(game, Vector2(GameRenderTestSupport::Width, GameRenderTestSupport::Height));  // Debug empty
    Debug::Print("Selected: cube-0-6 (61.70)", Vector2(5, 5), Vector4(0.2f, 1.0f, 0.2f, 1.0f));
    Debug::Print("Sees: sphere-3-4", Vector2(5, 10), Debug::MAGENTA);
    Debug::Print("Press Q to change to select mode!", Vector2(5, 85), Debug::WHITE);
    Debug::Print("Mouse ray layers (M): all", Vector2(5, 90), Debug::YELLOW);
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), {}), "text");
}

TEST(GoldenImage, Cursor) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    RenderFrameOptions f = GoldenImageTests::SceneOnly();
    f.cursor = Vector2(320, 180);
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), f), "cursor");
}

TEST(GoldenImage, SameSceneTwice_ByteIdentical) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    GameLoop loop(game, Vector2(GameRenderTestSupport::Width, GameRenderTestSupport::Height));  // Debug empty
    Debug::DrawLine(Vector3(-20, 12, 40), Vector3(35, 10, -5), Debug::YELLOW);
    Debug::Print("determinism", Vector2(5, 5));
    RenderFrameOptions f;
    f.cursor = Vector2(100, 100);
    const Image a = GoldenImageTests::Render(*renderer, game.GetWorld(), f);
    const Image b = GoldenImageTests::Render(*renderer, game.GetWorld(), f);
    EXPECT_TRUE(a.rgba == b.rgba);
}
