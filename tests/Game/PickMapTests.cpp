// The pick map against the mouse ray: for every 8th pixel of a 640x360 view, the object that
// BuildRayFromMouse + RaycastClosest hits (all layers) is the object the pick map shows there.
//
//   camera --ray through pixel centre--> first volume hit   ==   pick map pixel's world ID
//
// Disagreement is allowed only on silhouettes (the meshes are inscribed polygons): at most 0.5%.
#include <gtest/gtest.h>

#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameRenderTestSupport.h"
#include "MeshVolume.h"
#include "OBBVolume.h"
#include "MeshFile.h"
#include "SphereVolume.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

namespace PickMapTests {
    struct Agreement {
        int samples = 0;
        int agree = 0;
        int objectSamples = 0;  // samples where the ray or the map shows something other than floor/sky
        int objectAgree = 0;
        std::string firstMismatches;
    };

    Agreement Compare(const GameWorld& world, const Image& pick, int step = 8) {
        Agreement a;
        const Vector2 size(static_cast<float>(pick.width), static_cast<float>(pick.height));
        const GameObject* floor = nullptr;
        for (const auto& o : world.GetObjects()) {
            if (o->GetName() == "floor") floor = o.get();
        }
        const int floorID = floor ? floor->GetWorldID() : -2;
        int listed = 0;
        for (int y = step / 2; y < pick.height; y += step) {
            for (int x = step / 2; x < pick.width; x += step) {
                const Ray ray = CollisionDetection::BuildRayFromMouse(world.GetMainCamera(),
                                                                      Vector2(x + 0.5f, y + 0.5f), size);
                RaycastSettings settings;
                settings.layerMask = AllLayers;
                RayCollision hit;
                const int rayID = world.RaycastClosest(ray, hit, settings)
                                      ? static_cast<const GameObject*>(hit.node)->GetWorldID()
                                      : -1;
                const int mapID = GameTechRenderer::PickIDAt(pick, x, y);
                ++a.samples;
                a.agree += rayID == mapID;
                const bool object = (rayID >= 0 && rayID != floorID) || (mapID >= 0 && mapID != floorID);
                a.objectSamples += object;
                a.objectAgree += object && rayID == mapID;
                if (rayID != mapID && listed++ < 8) {
                    a.firstMismatches += " (" + std::to_string(x) + "," + std::to_string(y) + "): ray " +
                                         std::to_string(rayID) + " map " + std::to_string(mapID) + ";";
                }
            }
        }
        return a;
    }

    void ExpectAgreement(const Agreement& a) {
        ASSERT_GT(a.samples, 0);
        const double all = static_cast<double>(a.agree) / a.samples;
        const double objects = a.objectSamples ? static_cast<double>(a.objectAgree) / a.objectSamples : 1.0;
        std::printf("pick map agreement: %d of %d samples (%.2f%%), objects %d of %d (%.2f%%)\n", a.agree, a.samples,
                    all * 100.0, a.objectAgree, a.objectSamples, objects * 100.0);
        EXPECT_GE(all, 0.995) << a.agree << " of " << a.samples << " agree;" << a.firstMismatches;
        // Objects are where silhouettes are; still nearly all of their samples must agree.
        EXPECT_GE(objects, 0.97) << a.objectAgree << " of " << a.objectSamples << " object samples agree;"
                                 << a.firstMismatches;
        EXPECT_GT(a.objectSamples, 50) << "the view should show objects, not only floor and sky";
    }

    // Rotated boxes, spheres and capsules in front of the grid, in view of the default camera.
    void AddRotatedObjects(GameWorld& world) {
        for (int i = 0; i < 6; ++i) {
            const float a = 20.0f + 23.0f * static_cast<float>(i);
            const Quaternion q = Quaternion::EulerAnglesToQuaternion(a, 1.7f * a, 0.6f * a);
            const Vector3 base(-14.0f + 5.0f * static_cast<float>(i), 4.0f, 38.0f - 4.0f * static_cast<float>(i));

            auto box = std::make_unique<GameObject>("rot-box-" + std::to_string(i));
            const Vector3 half(1.5f, 0.6f + 0.2f * static_cast<float>(i), 1.0f);
            box->SetBoundingVolume(std::make_unique<OBBVolume>(half));
            box->GetTransform().SetPosition(base).SetOrientation(q).SetScale(half * 2.0f);
            world.AddGameObject(std::move(box));

            auto capsule = std::make_unique<GameObject>("rot-capsule-" + std::to_string(i));
            capsule->SetBoundingVolume(std::make_unique<CapsuleVolume>(2.0f, 0.8f));
            capsule->GetTransform().SetPosition(base + Vector3(0, 6, 0)).SetOrientation(q);
            world.AddGameObject(std::move(capsule));

            auto sphere = std::make_unique<GameObject>("rot-sphere-" + std::to_string(i));
            sphere->SetBoundingVolume(std::make_unique<SphereVolume>(1.3f));
            sphere->GetTransform().SetPosition(base + Vector3(2.5f, 11, 0)).SetOrientation(q);
            world.AddGameObject(std::move(sphere));
        }
    }
}

TEST(PickMap, DefaultScene_AgreesWithMouseRays) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    Image pick;
    const Status s = renderer->RenderPickMap(game.GetWorld(), pick);
    ASSERT_TRUE(s.IsOk()) << s.Message();
    PickMapTests::ExpectAgreement(PickMapTests::Compare(game.GetWorld(), pick));
}

TEST(PickMap, RotatedObjects_AgreeWithMouseRays) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    PickMapTests::AddRotatedObjects(game.GetWorld());
    Image pick;
    const Status s = renderer->RenderPickMap(game.GetWorld(), pick);
    ASSERT_TRUE(s.IsOk()) << s.Message();
    PickMapTests::ExpectAgreement(PickMapTests::Compare(game.GetWorld(), pick));
}

TEST(PickMap, CloseCamera_AgreesWithMouseRays) {
    // Near the grid, objects cover many pixels and silhouettes are long.
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    PickMapTests::AddRotatedObjects(game.GetWorld());
    game.GetWorld().GetMainCamera().SetPosition(Vector3(-12, 18, 36)).SetPitch(-28).SetYaw(330);
    Image pick;
    const Status s = renderer->RenderPickMap(game.GetWorld(), pick);
    ASSERT_TRUE(s.IsOk()) << s.Message();
    PickMapTests::ExpectAgreement(PickMapTests::Compare(game.GetWorld(), pick, 4));
}

TEST(PickMap, MeshObjects_AgreeWithMouseRays) {
    // Two tori (Assets/Meshes/torus.obj), one flat and one on edge, close to the camera: the
    // drawn triangles and the ray-tested triangles are the same, holes included.
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    std::shared_ptr<const TriangleMesh> torus;
    std::string error;
    ASSERT_TRUE(LoadMeshFile(std::string(NCL_ASSET_DIR) + "Meshes/torus.obj", torus, error)) << error;
    TutorialGame game;
    GameWorld& world = game.GetWorld();
    const Vector3 positions[] = {{-20, 12, 30}, {-14, 12, 26}};
    const Quaternion orientations[] = {Quaternion::EulerAnglesToQuaternion(20, 10, 0),
                                       Quaternion::EulerAnglesToQuaternion(80, 40, 0)};
    std::vector<int> torusIDs;
    for (int i = 0; i < 2; ++i) {
        auto o = std::make_unique<GameObject>("torus-" + std::to_string(i));
        o->SetBoundingVolume(std::make_unique<MeshVolume>(torus));
        o->GetTransform().SetPosition(positions[i]).SetOrientation(orientations[i]);
        torusIDs.push_back(world.AddGameObject(std::move(o))->GetWorldID());
    }
    world.GetMainCamera().SetPosition(Vector3(-26, 16, 40)).SetPitch(-15).SetYaw(330);
    Image pick;
    const Status s = renderer->RenderPickMap(world, pick);
    ASSERT_TRUE(s.IsOk()) << s.Message();
    int torusPixels = 0;
    for (int y = 0; y < pick.height; y += 4) {
        for (int x = 0; x < pick.width; x += 4) {
            const int id = GameTechRenderer::PickIDAt(pick, x, y);
            torusPixels += (id == torusIDs[0] || id == torusIDs[1]) ? 1 : 0;
        }
    }
    EXPECT_GT(torusPixels, 300);  // the tori fill a good part of the view
    PickMapTests::ExpectAgreement(PickMapTests::Compare(world, pick, 4));
}

TEST(PickMap, InactiveObject_NotDrawn) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    TutorialGame game;
    Image before;
    ASSERT_TRUE(renderer->RenderPickMap(game.GetWorld(), before).IsOk());
    GameObject* cube = nullptr;
    for (const auto& o : game.GetWorld().GetObjects()) {
        if (!cube && o->GetName().rfind("cube-", 0) == 0) cube = o.get();
    }
    ASSERT_NE(cube, nullptr);
    int shown = 0;
    for (int y = 0; y < before.height; ++y)
        for (int x = 0; x < before.width; ++x) shown += GameTechRenderer::PickIDAt(before, x, y) == cube->GetWorldID();
    ASSERT_GT(shown, 0) << cube->GetName() << " should be in view";
    cube->SetActive(false);
    Image after;
    ASSERT_TRUE(renderer->RenderPickMap(game.GetWorld(), after).IsOk());
    for (int y = 0; y < after.height; ++y)
        for (int x = 0; x < after.width; ++x) ASSERT_NE(GameTechRenderer::PickIDAt(after, x, y), cube->GetWorldID());
}

TEST(PickMap, EncodeDecode_RoundTrips) {
    for (int id : {-1, 0, 1, 254, 255, 256, 65535, 70000, 16777214}) {
        const auto c = GameTechRenderer::EncodePickID(id);
        const std::uint8_t rgba[4] = {c[0], c[1], c[2], 255};
        EXPECT_EQ(GameTechRenderer::DecodePickID(rgba), id);
    }
    const std::uint8_t background[4] = {0, 0, 0, 255};
    EXPECT_EQ(GameTechRenderer::DecodePickID(background), -1);
}
