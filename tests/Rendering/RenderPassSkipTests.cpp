// The renderer's skipped passes (GameTechRenderer.h): one renderer kept across changes to the
// world, the camera and the overlays gives, after each change, the same bytes as a renderer made
// for that state alone; and it redraws only the passes the change reaches.
//
//   kept renderer:  state 0 -> state 1 -> ... (shadow map, picture and its copy reused)
//   fresh renderer: state k alone                  ==  byte for byte, every k
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "Debug.h"
#include "Game/GameRenderTestSupport.h"

namespace RenderPassSkipTests {
    using namespace NCL;
    using namespace NCL::CSC8503;
    using namespace NCL::Maths;
    using namespace NCL::Rendering;

    Image Frame(GameTechRenderer& r, const GameWorld& world, const RenderFrameOptions& frame) {
        Image image;
        EXPECT_TRUE(r.Render(world, frame).IsOk());
        EXPECT_TRUE(r.ReadPixels(image).IsOk());
        return image;
    }

    // The picture a renderer created for this frame alone draws (nothing to reuse).
    Image FreshFrame(HeadlessContext& ctx, const GameWorld& world, const RenderFrameOptions& frame) {
        std::unique_ptr<GameTechRenderer> fresh;
        const Status s = GameRenderTestSupport::CreateRenderer(ctx, fresh);
        EXPECT_TRUE(s.IsOk()) << s.Message();
        return fresh ? Frame(*fresh, world, frame) : Image();
    }

    TEST(RenderPasses, SameFrameTwice_DrawsNothingTheSecondTime) {
        NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
        TutorialGame game;
        GameRenderTestSupport::Click(game, Vector2(320, 180));
        const RenderFrameOptions frame{.cursor = Vector2(320, 180)};
        const Image first = Frame(*renderer, game.GetWorld(), frame);
        const Image second = Frame(*renderer, game.GetWorld(), frame);
        EXPECT_EQ(renderer->ShadowPassesDrawn(), 1);
        EXPECT_EQ(renderer->ScenePassesDrawn(), 1);
        EXPECT_TRUE(first.rgba == second.rgba);
    }

    TEST(RenderPasses, EachChange_GivesTheFreshRenderersBytes_RedrawingOnlyWhatItReaches) {
        NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
        TutorialGame game;
        GameRenderTestSupport::Click(game, Vector2(320, 180));
        GameWorld& world = game.GetWorld();
        // An object inside the 10x10 grid (x and z from 0 to 31.5, 3.5 apart), away from its edges,
        // so that moving it along its row leaves the light's box (fitted to all objects) unchanged.
        GameObject* inner = nullptr;
        for (const auto& o : world.GetObjects()) {
            const Vector3 p = o->GetTransform().GetPosition();
            if (!inner && o->GetLayer() != GameLayer::Floor && p.x > 10 && p.x < 20 && p.z > 10 && p.z < 20) {
                inner = o.get();
            }
        }
        ASSERT_NE(inner, nullptr);
        RenderFrameOptions frame{.cursor = Vector2(320, 180)};

        struct Step {
            const char* change;
            std::function<void()> apply;
            int shadowPasses;  // drawn by this step's Render
            int scenePasses;
        };
        const Vector3 home = inner->GetTransform().GetPosition();
        const Vector3 eye = world.GetMainCamera().GetPosition();
        const Step steps[] = {
            {"first frame", [] {}, 1, 1},
            {"cursor moved", [&] { frame.cursor = Vector2(300, 150); }, 0, 0},
            {"text added", [&] { Debug::Print("skipped passes", Vector2(5, 10), Vector4(1, 1, 0, 1)); }, 0, 0},
            {"cursor back, text gone", [&] { frame.cursor = Vector2(320, 180); Debug::Clear(); }, 0, 0},
            {"object recoloured", [&] { inner->SetColour(Vector4(0.9f, 0.2f, 0.6f, 1)); }, 0, 1},
            {"line added", [&] { Debug::DrawLine(Vector3(-20, 5, 0), Vector3(20, 5, -20), Vector4(1, 0, 0, 1)); }, 0, 0},
            // Along its row, inside the light's box (the grid spans x 0..31.5): only the shadow
            // pass's own inputs show the move.
            {"object moved", [&] { inner->GetTransform().SetPosition(home + Vector3(1.0f, 0, 0)); }, 1, 1},
            {"camera moved", [&] { world.GetMainCamera().SetPosition(eye + Vector3(2, 1, 0)); }, 0, 1},
            {"cursor hidden", [&] { frame.cursor.reset(); }, 0, 0},
            {"overlays off", [&] { Debug::Clear(); }, 0, 0},
            // Drawn bare, so no copy is made: the copy keeps the moved camera's picture.
            {"camera back", [&] { world.GetMainCamera().SetPosition(eye); }, 0, 1},
            // The copy's picture and depth under two lines, depth tested against the copy's depth:
            // one through the inner object's row, one along the floor's centre (y = -2), where the
            // floor's surface hides or shows it by depth alone.
            {"camera moved again, lines through a row and the floor", [&] {
                 world.GetMainCamera().SetPosition(eye + Vector3(2, 1, 0));
                 Debug::DrawLine(home - Vector3(40, 0, 0), home + Vector3(40, 0, 0), Vector4(0, 1, 1, 1));
                 Debug::DrawLine(Vector3(-40, -2, 0), Vector3(40, -2, 0), Vector4(1, 0, 1, 1));
             }, 0, 0},
            {"object back", [&] { inner->GetTransform().SetPosition(home); }, 1, 1},
        };
        Image previous;
        for (const Step& step : steps) {
            SCOPED_TRACE(step.change);
            step.apply();
            const int shadowBefore = renderer->ShadowPassesDrawn();
            const int sceneBefore = renderer->ScenePassesDrawn();
            const Image kept = Frame(*renderer, world, frame);
            EXPECT_EQ(renderer->ShadowPassesDrawn() - shadowBefore, step.shadowPasses);
            EXPECT_EQ(renderer->ScenePassesDrawn() - sceneBefore, step.scenePasses);
            const Image fresh = FreshFrame(*ctx, world, frame);
            ASSERT_EQ(kept.rgba.size(), fresh.rgba.size());
            EXPECT_TRUE(kept.rgba == fresh.rgba) << "the kept renderer's picture differs from a fresh renderer's";
            // Each change shows, so that a stale pass could not pass unseen.
            EXPECT_FALSE(kept.rgba == previous.rgba) << "the change did not change the picture";
            previous = kept;
        }
        Debug::Clear();
    }

    TEST(RenderPasses, PickMap_RedrawnOnlyWhenWhatItShowsChanges) {
        // Kept renderer's pick map after each change == a fresh renderer's; a recolour (not in the
        // pick map) and a Render in between draw no pick pass, a move or a camera move one each.
        NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
        TutorialGame game;
        GameWorld& world = game.GetWorld();
        GameObject* object = nullptr;
        for (const auto& o : world.GetObjects()) {
            if (!object && o->GetLayer() != GameLayer::Floor) object = o.get();
        }
        ASSERT_NE(object, nullptr);
        auto pick = [&](GameTechRenderer& r) {
            Image image;
            EXPECT_TRUE(r.RenderPickMap(world, image).IsOk());
            return image;
        };
        auto fresh = [&] {
            std::unique_ptr<GameTechRenderer> f;
            EXPECT_TRUE(GameRenderTestSupport::CreateRenderer(*ctx, f).IsOk());
            return f ? pick(*f) : Image();
        };
        const struct {
            const char* change;
            std::function<void()> apply;
            int pickPasses;
        } steps[] = {
            {"first", [] {}, 1},
            {"nothing", [] {}, 0},
            {"recoloured, a picture drawn", [&] {
                 object->SetColour(Vector4(0.1f, 0.9f, 0.3f, 1));
                 (void)Frame(*renderer, world, {});
             }, 0},
            {"object moved", [&] { object->GetTransform().SetPosition(object->GetTransform().GetPosition() + Vector3(0, 2, 0)); }, 1},
            {"camera moved", [&] { world.GetMainCamera().SetPosition(world.GetMainCamera().GetPosition() + Vector3(1, 1, 0)); }, 1},
        };
        Image previous;
        for (const auto& step : steps) {
            SCOPED_TRACE(step.change);
            step.apply();
            const int before = renderer->PickPassesDrawn();
            const Image kept = pick(*renderer);
            EXPECT_EQ(renderer->PickPassesDrawn() - before, step.pickPasses);
            EXPECT_TRUE(kept.rgba == fresh().rgba) << "the kept pick map differs from a fresh renderer's";
            if (step.pickPasses > 0 && !previous.rgba.empty()) {
                EXPECT_FALSE(kept.rgba == previous.rgba);
            }
            previous = kept;
        }
    }

    TEST(RenderPasses, Resize_RedrawsAtTheNewSize) {
        NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
        TutorialGame game;
        const RenderFrameOptions frame{.cursor = Vector2(10, 10)};
        (void)Frame(*renderer, game.GetWorld(), frame);
        ASSERT_TRUE(renderer->Resize(320, 180).IsOk());
        const Image small = Frame(*renderer, game.GetWorld(), frame);
        EXPECT_EQ(renderer->ScenePassesDrawn(), 2);
        std::unique_ptr<GameTechRenderer> fresh;
        ASSERT_TRUE(GameRenderTestSupport::CreateRenderer(*ctx, fresh, 320, 180).IsOk());
        EXPECT_TRUE(small.rgba == Frame(*fresh, game.GetWorld(), frame).rgba);
    }

    TEST(RenderPasses, EmptyFrame_IsTheSkyAndTheNextRenderRedraws) {
        NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
        TutorialGame game;
        const Image before = Frame(*renderer, game.GetWorld(), {});
        ASSERT_TRUE(renderer->RenderEmptyFrame().IsOk());
        Image empty;
        ASSERT_TRUE(renderer->ReadPixels(empty).IsOk());
        // The default sky (0.53, 0.72, 0.90) in 8 bits: 255 * c = 135.15, 183.6, 229.49999 (0.9f is
        // just below 0.9), so 135, 184 and 229 or 230 as the driver rounds the last.
        const std::uint8_t* p = empty.Pixel(7, 5);
        EXPECT_EQ(p[0], 135);
        EXPECT_EQ(p[1], 184);
        EXPECT_NEAR(p[2], 229.5, 0.5);
        EXPECT_TRUE(Frame(*renderer, game.GetWorld(), {}).rgba == before.rgba);
        EXPECT_EQ(renderer->ScenePassesDrawn(), 2);
        EXPECT_EQ(renderer->ShadowPassesDrawn(), 1);
    }
}  // namespace RenderPassSkipTests
