// Golden images: fixed scenes at 640x360 compared on decoded RGBA with tests/golden/*.png, by
// the scheme of GoldenCompare.h (exact hash, else a per-driver tolerance; diff images on failure;
// NCL_UPDATE_GOLDENS=1 rewrites the goldens), and by what each must show, on any driver
// (GoldenRegions.h): each region check is also run on the picture without the element, and
// must fail there.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "GameRenderTestSupport.h"
#include "GameLoop.h"
#include "GoldenCompare.h"
#include "GoldenRegions.h"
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
    // A left click on a cube in the front row: it turns green. Its pixels, by the pick map of the same view, are green; unselected, in the plain scene,
    // they are not.
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame plainGame;
    const Image plain = GoldenImageTests::Render(*renderer, plainGame.GetWorld(), GoldenImageTests::SceneOnly());
    TutorialGame game;
    GameRenderTestSupport::Click(game, Vector2(406, 244));
    ASSERT_NE(game.GetSelectedObject(), nullptr);
    EXPECT_EQ(game.GetSelectedObject()->GetColour(), TutorialGame::SelectedColour);
    const Image frame = GoldenImageTests::Render(*renderer, game.GetWorld(), GoldenImageTests::SceneOnly());
    Image pick;
    const Status s = renderer->RenderPickMap(game.GetWorld(), pick);
    ASSERT_TRUE(s.IsOk()) << s.Message();
    const int id = game.GetSelectedObject()->GetWorldID();
    EXPECT_EQ(GameTechRenderer::PickIDAt(pick, 406, 244), id);
    EXPECT_TRUE(GoldenRegions::SelectionColoured(frame, pick, id, GameTechRenderer::PickIDAt, TutorialGame::SelectedColour));
    EXPECT_FALSE(GoldenRegions::SelectionColoured(plain, pick, id, GameTechRenderer::PickIDAt, TutorialGame::SelectedColour));
    GoldenImageTests::ExpectMatchesGolden(*ctx, frame, "selected_object");
}

TEST(GoldenImage, DebugRay) {
    // A yellow ray across the grid, a magenta one ending in a cube, and an axis cross.
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    GameLoop loop(game, Vector2(GameRenderTestSupport::Width, GameRenderTestSupport::Height));  // Debug empty
    // Each line's projection (GLM's camera matrices) carries its colour; in the plain scene no
    // line's does. The magenta line ends at (0, 10, 0), inside a cube: 80% of its points suffice;
    // axis points start at 20% of the way, where the three axes no longer overlap.
    Debug::DrawLine(Vector3(-20, 12, 40), Vector3(35, 10, -5), Debug::YELLOW, 3.0f);
    Debug::DrawLine(Vector3(-10, 10, 10), Vector3(0, 10, 0), Debug::MAGENTA);
    Debug::DrawAxisLines(Matrix4::Translation(Vector3(-8, 4, 30)), 6.0f);
    RenderFrameOptions f;
    f.debugText = false;
    const Image frame = GoldenImageTests::Render(*renderer, game.GetWorld(), f);
    const Image plain = GoldenImageTests::Render(*renderer, game.GetWorld(), GoldenImageTests::SceneOnly());
    const glm::dmat4 vp = GoldenRegions::ViewProjection(game.GetWorld().GetMainCamera(),
                                                        double(GameRenderTestSupport::Width) / GameRenderTestSupport::Height);
    struct Line {
        Vector3 a, b;
        Vector4 colour;
        double from;
    };
    const Vector3 o(-8, 4, 30);
    const Line lines[] = {{Vector3(-20, 12, 40), Vector3(35, 10, -5), Debug::YELLOW, 0.05},
                          {Vector3(-10, 10, 10), Vector3(0, 10, 0), Debug::MAGENTA, 0.05},
                          {o, o + Vector3(6, 0, 0), Debug::RED, 0.2},
                          {o, o + Vector3(0, 6, 0), Debug::GREEN, 0.2},
                          {o, o + Vector3(0, 0, 6), Debug::BLUE, 0.2}};
    for (const Line& l : lines) {
        SCOPED_TRACE(testing::Message() << "line to (" << l.b.x << ", " << l.b.y << ", " << l.b.z << ")");
        EXPECT_TRUE(GoldenRegions::LineDrawn(frame, vp, l.a, l.b, l.colour, 0.8, l.from));
        EXPECT_FALSE(GoldenRegions::LineDrawn(plain, vp, l.a, l.b, l.colour, 0.8, l.from));
    }
    GoldenImageTests::ExpectMatchesGolden(*ctx, frame, "debug_ray");
}

TEST(GoldenImage, Text) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    GameLoop loop(game, Vector2(GameRenderTestSupport::Width, GameRenderTestSupport::Height));  // Debug empty
    // Every changed pixel lies in a line's box, each box's quarters hold its colour; the plain
    // scene fails the second.
    const std::vector<GoldenRegions::TextLine> lines = {
        {"Selected: cube-0-6 (61.70)", Vector2(5, 5), Vector4(0.2f, 1.0f, 0.2f, 1.0f)},
        {"Sees: sphere-3-4", Vector2(5, 10), Debug::MAGENTA},
        {"Press Q to change to select mode!", Vector2(5, 85), Debug::WHITE},
        {"Mouse ray layers (M): all", Vector2(5, 90), Debug::YELLOW}};
    for (const auto& l : lines) Debug::Print(l.text, l.position, l.colour);
    const Image frame = GoldenImageTests::Render(*renderer, game.GetWorld(), {});
    const Image plain = GoldenImageTests::Render(*renderer, game.GetWorld(), GoldenImageTests::SceneOnly());
    EXPECT_TRUE(GoldenRegions::TextCovers(frame, plain, lines));
    EXPECT_FALSE(GoldenRegions::TextCovers(plain, plain, lines));
    std::vector<GoldenRegions::TextLine> moved = lines;
    moved[1].position.y = 20;  // a line drawn 10% lower than where it is checked
    EXPECT_FALSE(GoldenRegions::TextCovers(frame, plain, moved));
    GoldenImageTests::ExpectMatchesGolden(*ctx, frame, "text");
}

TEST(GoldenImage, Cursor) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    // The arrow's pixels sit at the mouse and fill it; not so without a cursor or at another pixel.
    RenderFrameOptions f = GoldenImageTests::SceneOnly();
    f.cursor = Vector2(320, 180);
    const Image frame = GoldenImageTests::Render(*renderer, game.GetWorld(), f);
    const Image plain = GoldenImageTests::Render(*renderer, game.GetWorld(), GoldenImageTests::SceneOnly());
    EXPECT_TRUE(GoldenRegions::CursorAt(frame, plain, *f.cursor));
    EXPECT_FALSE(GoldenRegions::CursorAt(plain, plain, *f.cursor));
    EXPECT_FALSE(GoldenRegions::CursorAt(frame, plain, Vector2(330, 180)));
    GoldenImageTests::ExpectMatchesGolden(*ctx, frame, "cursor");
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

TEST(GoldenDriver, TheDriverTheRunAsksForIsTheOneThatDraws) {
    // The GoldenSoftpipe CTest sets GALLIUM_DRIVER=softpipe and NCL_EXPECT_GL_DRIVER=softpipe: were
    // the variable ignored, that run would be llvmpipe's again and prove nothing. Without it,
    // whatever Mesa picks draws (llvmpipe here).
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    const std::string drawn = ctx->Info().renderer;
    RecordProperty("gl_renderer", drawn);
    if (const char* want = std::getenv("NCL_EXPECT_GL_DRIVER")) {
        EXPECT_NE(drawn.find(want), std::string::npos) << "asked for " << want << ", drawn by " << drawn;
        EXPECT_EQ(GoldenCompare::ToleranceFor(drawn).window, std::string(want) == "llvmpipe" ? 0 : 6);
    } else {
        EXPECT_FALSE(drawn.empty());
    }
}
