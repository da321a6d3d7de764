// Objects far from the origin (1e7) and with zero or negative transform scale: rays hit them
// where their volumes are, and the renderer draws them (volumes at world size; scale is for
// drawing only and never reaches a matrix) without a GL error, a NaN or a crash.
//
//   camera (1e7, 5, 1e7+40) looking down -Z          zero-scale sphere  cube  negative-scale OBB
//                                                      x = 1e7-12       1e7      x = 1e7+12
#include <gtest/gtest.h>

#include <set>

#include "AABBVolume.h"
#include "CollisionDetection.h"
#include "Game/GameRenderTestSupport.h"
#include "OBBVolume.h"
#include "SphereVolume.h"

namespace ExtremeObjectsTests {
    using namespace NCL;
    using namespace NCL::CSC8503;
    using namespace NCL::Maths;

    constexpr float Far = 1e7f;   // float spacing at 1e7 is 1: positions below are exact integers
    constexpr float DistanceTolerance = 1.0f;   // one ulp of a coordinate at 1e7

    struct Scene {
        GameWorld world;
        GameObject* cube = nullptr;
        GameObject* zeroScale = nullptr;
        GameObject* negativeScale = nullptr;
        GameObject* zeroSize = nullptr;

        Scene() {
            cube = Add("far-cube", Vector3(Far, 5, Far), std::make_unique<AABBVolume>(Vector3(4, 4, 4)), Vector3(1, 1, 1));
            zeroScale = Add("zero-scale-sphere", Vector3(Far - 12, 5, Far), std::make_unique<SphereVolume>(3.0f),
                            Vector3(0, 0, 0));
            negativeScale = Add("negative-scale-obb", Vector3(Far + 12, 5, Far),
                                std::make_unique<OBBVolume>(Vector3(3, 3, 3)), Vector3(-2, -1, -3));
            zeroSize = Add("zero-size-box", Vector3(Far, 14, Far), std::make_unique<AABBVolume>(Vector3(0, 0, 0)),
                           Vector3(1, 1, 1));
            world.GetMainCamera().SetPosition(Vector3(Far, 5, Far + 40)).SetPitch(0).SetYaw(0);
        }

        GameObject* Add(const char* name, const Vector3& at, std::unique_ptr<CollisionVolume> v, const Vector3& scale) {
            auto o = std::make_unique<GameObject>(name);
            o->GetTransform().SetPosition(at).SetScale(scale);
            o->SetBoundingVolume(std::move(v));
            return world.AddGameObject(std::move(o));
        }

        // Casts down -Z from (x, 5, 1e7+40); returns the object hit, or null.
        const GameObject* CastAt(float x, RayCollision& hit) const {
            hit = RayCollision();
            if (!world.RaycastClosest(Ray(Vector3(x, 5, Far + 40), Vector3(0, 0, -1)), hit)) {
                return nullptr;
            }
            return static_cast<const GameObject*>(hit.node);
        }
    };

    TEST(ExtremeObjects, At1e7_HitAtTheRightDistance) {
        Scene s;
        RayCollision hit;
        EXPECT_EQ(s.CastAt(Far, hit), s.cube);
        EXPECT_NEAR(hit.rayDistance, 36.0f, DistanceTolerance);
        EXPECT_NEAR(hit.collidedAt.z, Far + 4, DistanceTolerance);
        EXPECT_NEAR(hit.normal.z, 1.0f, 1e-5f);
    }

    TEST(ExtremeObjects, ZeroScale_HitAsItsVolume) {
        Scene s;
        RayCollision hit;
        EXPECT_EQ(s.CastAt(Far - 12, hit), s.zeroScale);
        EXPECT_NEAR(hit.rayDistance, 37.0f, DistanceTolerance);
    }

    TEST(ExtremeObjects, NegativeScale_HitAsItsVolumeWithOutwardNormal) {
        Scene s;
        RayCollision hit;
        EXPECT_EQ(s.CastAt(Far + 12, hit), s.negativeScale);
        EXPECT_NEAR(hit.rayDistance, 37.0f, DistanceTolerance);
        EXPECT_NEAR(hit.normal.z, 1.0f, 1e-5f);
    }

    TEST(ExtremeObjects, MouseRayAt1e7_PicksTheCubeAtTheCentre) {
        Scene s;
        const Vector2 screen(GameRenderTestSupport::Width, GameRenderTestSupport::Height);
        const Ray ray = CollisionDetection::BuildRayFromMouse(s.world.GetMainCamera(), screen * 0.5f, screen);
        ASSERT_TRUE(ray.IsValid());
        RayCollision hit;
        ASSERT_TRUE(s.world.RaycastClosest(ray, hit));
        EXPECT_EQ(hit.node, s.cube);
        EXPECT_NEAR(hit.rayDistance, 36.0f - s.world.GetMainCamera().GetNearPlane(), DistanceTolerance);
    }

    TEST(ExtremeObjects, DrawnWithoutErrors_AndThePickMapShowsWhatRaysHit) {
        NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
        Scene s;
        ASSERT_TRUE(renderer->Render(s.world).IsOk());
        NCL::Rendering::Image picture;
        ASSERT_TRUE(renderer->ReadPixels(picture).IsOk());
        NCL::Rendering::Image pick;
        ASSERT_TRUE(renderer->RenderPickMap(s.world, pick).IsOk());
        std::set<int> seen;
        for (int y = 0; y < pick.height; ++y) {
            for (int x = 0; x < pick.width; ++x) {
                seen.insert(NCL::CSC8503::GameTechRenderer::PickIDAt(pick, x, y));
            }
        }
        EXPECT_TRUE(seen.count(s.cube->GetWorldID()));
        EXPECT_TRUE(seen.count(s.zeroScale->GetWorldID()));
        EXPECT_TRUE(seen.count(s.negativeScale->GetWorldID()));
        EXPECT_EQ(NCL::CSC8503::GameTechRenderer::PickIDAt(pick, pick.width / 2, pick.height / 2), s.cube->GetWorldID());
    }

    TEST(ExtremeObjects, CameraAtOriginLookingAt1e7_DrawsWithoutErrors) {
        NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
        Scene s;
        s.world.GetMainCamera().SetPosition(Vector3(0, 0, 0)).SetFarPlane(3e7f).SetYaw(315);
        EXPECT_TRUE(renderer->Render(s.world).IsOk());
        NCL::Rendering::Image pick;
        EXPECT_TRUE(renderer->RenderPickMap(s.world, pick).IsOk());
    }
}  // namespace ExtremeObjectsTests
