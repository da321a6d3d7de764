// TutorialGame without GL: the world it builds, the camera, and each key and click, driven frame
// by frame through GameLoop as the demo is (set the input, GameLoop::Step, start the next input
// frame). Pixels are found, not guessed: an object's centre is
// projected with the camera's matrices and the pick is confirmed with BuildRayFromMouse +
// RaycastClosest before a test relies on it. The window is 640x360 throughout.
#include "TutorialGameTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;


using TutorialGameTests::Driver;
using TutorialGameTests::TutorialGameTest;
using TutorialGameTests::Near;
using TutorialGameTests::Pick;
using TutorialGameTests::PixelOf;
using TutorialGameTests::Project;
using TutorialGameTests::Screen;
using TutorialGameTests::SkyPixel;


// ---- The world ---------------------------------------------------------------------------------

TEST_F(TutorialGameTest, SameSeed_SameWorld_OtherSeed_OtherWorld) {
    // Two games from seed 1234 list the same objects at the same places; seed 99 does not.
    TutorialGame a(1234), b(1234), c(99);
    const auto& oa = a.GetWorld().GetObjects();
    const auto& ob = b.GetWorld().GetObjects();
    ASSERT_EQ(oa.size(), ob.size());
    for (size_t i = 0; i < oa.size(); ++i) {
        EXPECT_EQ(oa[i]->GetName(), ob[i]->GetName());
        EXPECT_EQ(oa[i]->GetLayer(), ob[i]->GetLayer());
        EXPECT_EQ(oa[i]->GetBoundingVolume()->type, ob[i]->GetBoundingVolume()->type);
        const Transform& ta = oa[i]->GetTransform();
        const Transform& tb = ob[i]->GetTransform();
        EXPECT_EQ(ta.GetPosition(), tb.GetPosition());
        const Quaternion& qa = ta.GetOrientation();
        const Quaternion& qb = tb.GetOrientation();
        EXPECT_TRUE(qa.x == qb.x && qa.y == qb.y && qa.z == qb.z && qa.w == qb.w) << oa[i]->GetName();
    }
    std::vector<std::string> namesA, namesC;
    for (const auto& o : oa) namesA.push_back(o->GetName());
    for (const auto& o : c.GetWorld().GetObjects()) namesC.push_back(o->GetName());
    EXPECT_NE(namesA, namesC);
}

TEST_F(TutorialGameTest, EveryObjectHasAUniqueName) {
    // 10x10 grid + floor + torus: 102 names, no two alike, none empty.
    TutorialGame game;
    std::set<std::string> names;
    for (const auto& o : game.GetWorld().GetObjects()) {
        EXPECT_FALSE(o->GetName().empty());
        EXPECT_TRUE(names.insert(o->GetName()).second) << "duplicate name " << o->GetName();
    }
    EXPECT_EQ(names.size(), 102u);
}

TEST_F(TutorialGameTest, EveryVolumeTypeIsPresent_EachOnItsLayer) {
    // AABB cubes and OBBs on Cubes, spheres on Spheres, capsules on Capsules, the torus (a mesh)
    // on Meshes, the floor (an AABB) on Floor; every object has a volume.
    TutorialGame game;
    ASSERT_EQ(game.MissingAssets(), "");
    int aabb = 0, obb = 0, sphere = 0, capsule = 0, mesh = 0, floors = 0;
    for (const auto& o : game.GetWorld().GetObjects()) {
        ASSERT_NE(o->GetBoundingVolume(), nullptr) << o->GetName();
        const VolumeType type = o->GetBoundingVolume()->type;
        if (o->GetName() == "floor") {
            EXPECT_EQ(type, VolumeType::AABB);
            EXPECT_EQ(o->GetLayer(), GameLayer::Floor);
            ++floors;
            continue;
        }
        switch (type) {
            case VolumeType::AABB: ++aabb; EXPECT_EQ(o->GetLayer(), GameLayer::Cubes) << o->GetName(); break;
            case VolumeType::OBB: ++obb; EXPECT_EQ(o->GetLayer(), GameLayer::Cubes) << o->GetName(); break;
            case VolumeType::Sphere: ++sphere; EXPECT_EQ(o->GetLayer(), GameLayer::Spheres) << o->GetName(); break;
            case VolumeType::Capsule: ++capsule; EXPECT_EQ(o->GetLayer(), GameLayer::Capsules) << o->GetName(); break;
            case VolumeType::Mesh: ++mesh; EXPECT_EQ(o->GetLayer(), GameLayer::Meshes) << o->GetName(); break;
            default: ADD_FAILURE() << o->GetName() << " has an unexpected volume type";
        }
    }
    EXPECT_GT(aabb, 0);
    EXPECT_GT(obb, 0);
    EXPECT_GT(sphere, 0);
    EXPECT_GT(capsule, 0);
    EXPECT_EQ(mesh, 1);
    EXPECT_EQ(floors, 1);
}

TEST_F(TutorialGameTest, MissingMeshFile_WorldWithoutTorus_AndTheReason) {
    // An asset folder without Meshes/torus.obj: the grid and floor are built, the torus is not.
    TutorialGame game(1234, "/nonexistent-assets");
    EXPECT_EQ(game.MissingAssets(), "/nonexistent-assets/Meshes/torus.obj: cannot read mesh: No such file or directory");
    EXPECT_EQ(game.GetWorld().GetObjectCount(), 101u);
}

TEST_F(TutorialGameTest, InitCamera_TheTutorialsDefaults) {
    // position (-60, 40, 60), pitch -15, yaw 315, near 0.1, far 500.
    TutorialGame game;
    const Camera& cam = game.GetWorld().GetMainCamera();
    EXPECT_EQ(cam.GetPosition(), Vector3(-60, 40, 60));
    EXPECT_FLOAT_EQ(cam.GetPitch(), -15.0f);
    EXPECT_FLOAT_EQ(cam.GetYaw(), 315.0f);
    EXPECT_FLOAT_EQ(cam.GetNearPlane(), 0.1f);
    EXPECT_FLOAT_EQ(cam.GetFarPlane(), 500.0f);
    EXPECT_FALSE(game.InSelectionMode());
    EXPECT_EQ(game.GetSelectedObject(), nullptr);
    EXPECT_STREQ(game.GetMouseMask().name, "all");
}

// ---- Modes and selection -----------------------------------------------------------------------

TEST_F(TutorialGameTest, Q_TogglesSelectMode_AndTheHelpTextSaysWhich) {
    // camera mode -> Q -> select mode -> Q -> camera mode; the help line names the other mode.
    Driver d;
    d.Frame();
    EXPECT_FALSE(d.game.InSelectionMode());
    EXPECT_TRUE(d.HasText("Press Q to change to select mode!"));
    d.Tap(KeyboardKeys::Q);
    EXPECT_TRUE(d.game.InSelectionMode());
    EXPECT_TRUE(d.HasText("Press Q to change to camera mode!"));
    EXPECT_FALSE(d.HasText("Press Q to change to select mode!"));
    d.Frames(5);  // Q up: the mode stays
    EXPECT_TRUE(d.game.InSelectionMode());
    d.Tap(KeyboardKeys::Q);
    EXPECT_FALSE(d.game.InSelectionMode());
    EXPECT_TRUE(d.HasText("Press Q to change to select mode!"));
}

TEST_F(TutorialGameTest, Q_HeldDown_TogglesOnce) {
    // Q down for 10 frames is one press: select mode, not ten flips.
    Driver d;
    d.Frame([](InputState& in) { in.keyboard.SetKeyState(KeyboardKeys::Q, true); });
    d.Frames(9);
    EXPECT_TRUE(d.game.InSelectionMode());
}

TEST_F(TutorialGameTest, ClickOnAnObjectCentre_SelectsItGreen_PreviousGetsItsColourBack_MissClears) {
    // click cube A -> A green; click sphere B -> B green, A its own colour; click sky -> none.
    Driver d;
    GameObject* cube = d.Find("cube-0-4");
    GameObject* sphere = d.Find("sphere-0-7");
    ASSERT_TRUE(cube && sphere);
    const Vector4 cubeColour = cube->GetColour();
    const Vector4 sphereColour = sphere->GetColour();
    d.Tap(KeyboardKeys::Q);

    d.Click(PixelOf(d.game.GetWorld(), *cube));
    EXPECT_EQ(d.game.GetSelectedObject(), cube);
    EXPECT_EQ(cube->GetColour(), TutorialGame::SelectedColour);

    d.Click(PixelOf(d.game.GetWorld(), *sphere));
    EXPECT_EQ(d.game.GetSelectedObject(), sphere);
    EXPECT_EQ(sphere->GetColour(), TutorialGame::SelectedColour);
    EXPECT_EQ(cube->GetColour(), cubeColour);

    ASSERT_EQ(Pick(d.game.GetWorld(), SkyPixel), nullptr);
    d.Click(SkyPixel);
    EXPECT_EQ(d.game.GetSelectedObject(), nullptr);
    EXPECT_EQ(sphere->GetColour(), sphereColour);
    EXPECT_EQ(d.events.size(), 3u);
}

TEST_F(TutorialGameTest, EveryVolumeType_CanBeClicked) {
    // One object of each kind (AABB cube, OBB, sphere, capsule, and the floor) selected by a click
    // on its projected centre.
    Driver d;
    d.Tap(KeyboardKeys::Q);
    for (const char* name : {"cube-0-4", "obb-2-4", "sphere-0-7", "capsule-1-7"}) {
        GameObject* o = d.Find(name);
        ASSERT_NE(o, nullptr) << name;
        d.Click(PixelOf(d.game.GetWorld(), *o));
        EXPECT_EQ(d.game.GetSelectedObject(), o) << name;
    }
    const Vector2 floorPixel(320.0f, 355.0f);  // bottom of the picture, in front of the grid
    ASSERT_EQ(Pick(d.game.GetWorld(), floorPixel), d.Find("floor"));
    d.Click(floorPixel);
    EXPECT_EQ(d.game.GetSelectedObject(), d.Find("floor"));
}

TEST_F(TutorialGameTest, HeldButton_CastsOneRayPerPress) {
    // LEFT down for 20 frames: one ray (the tutorial's ButtonDown cast one per frame); up, then
    // down again: a second ray.
    Driver d;
    GameObject* cube = d.Find("cube-0-4");
    d.Tap(KeyboardKeys::Q);
    const Vector2 pixel = PixelOf(d.game.GetWorld(), *cube);
    d.Frame([&](InputState& in) {
        in.mouse.SetAbsolutePosition(pixel);
        in.mouse.SetButtonState(MouseButtons::LEFT, true);
    });
    d.Frames(19);
    EXPECT_EQ(d.events.size(), 1u);
    d.Frame([](InputState& in) { in.mouse.SetButtonState(MouseButtons::LEFT, false); });
    d.Frame([](InputState& in) { in.mouse.SetButtonState(MouseButtons::LEFT, true); });
    d.Frames(5);
    EXPECT_EQ(d.events.size(), 2u);
    EXPECT_EQ(d.game.GetSelectedObject(), cube);
}

TEST_F(TutorialGameTest, ClicksInCameraMode_DoNothing) {
    // No Q: a click on a cube's centre casts no ray and selects nothing.
    Driver d;
    GameObject* cube = d.Find("cube-0-4");
    d.Click(PixelOf(d.game.GetWorld(), *cube));
    EXPECT_TRUE(d.events.empty());
    EXPECT_EQ(d.game.GetSelectedObject(), nullptr);
    EXPECT_EQ(d.game.GetLastRayEvent(), nullptr);
    EXPECT_NE(cube->GetColour(), TutorialGame::SelectedColour);
    EXPECT_TRUE(Debug::GetDebugLines().empty());
}

TEST_F(TutorialGameTest, MouseRay_DrawnToTheHitPoint_ForRayLineSeconds) {
    // near plane o=======> hit point on the cube; the line lives RayLineSeconds (3 s = 180 frames).
    Driver d;
    d.Tap(KeyboardKeys::Q);
    d.Click(PixelOf(d.game.GetWorld(), *d.Find("cube-0-4")));
    ASSERT_EQ(d.events.size(), 1u);
    const RayEvent& e = d.events[0];
    ASSERT_EQ(Debug::GetDebugLines().size(), 1u);
    const Debug::DebugLineEntry& line = Debug::GetDebugLines()[0];
    EXPECT_TRUE(Near(line.start, e.ray.GetPosition(), 1e-5f));
    EXPECT_TRUE(Near(line.end, e.collision.collidedAt, 1e-5f));
    const int framesPerLife = static_cast<int>(TutorialGame::RayLineSeconds * 60.0f);
    d.Frames(framesPerLife - 10);  // well inside its life
    EXPECT_EQ(Debug::GetDebugLines().size(), 1u);
    d.Frames(20);  // well past it
    EXPECT_TRUE(Debug::GetDebugLines().empty());
}

TEST_F(TutorialGameTest, MouseRay_OnAMiss_DrawnToTheFarPlane) {
    // A sky click: the line runs from the ray origin `far` (500) units along the ray.
    Driver d;
    d.Tap(KeyboardKeys::Q);
    d.Click(SkyPixel);
    ASSERT_EQ(d.events.size(), 1u);
    EXPECT_FALSE(d.events[0].hit);
    ASSERT_EQ(Debug::GetDebugLines().size(), 1u);
    const Debug::DebugLineEntry& line = Debug::GetDebugLines()[0];
    const Ray& ray = d.events[0].ray;
    EXPECT_TRUE(Near(line.start, ray.GetPosition(), 1e-5f));
    EXPECT_TRUE(Near(line.end, ray.GetPosition() + ray.GetDirection() * 500.0f, 1e-3f));
}

TEST_F(TutorialGameTest, RayEvents_CarryFrameSourcePixelRaySettingsAndHit) {
    // One hit and one miss, each checked against BuildRayFromMouse through the pixel's centre.
    Driver d;
    d.Tap(KeyboardKeys::Q);  // frames 1, 2
    GameObject* cube = d.Find("cube-0-4");
    const Vector2 pixel = PixelOf(d.game.GetWorld(), *cube);
    d.Click(pixel);          // click on frame 3
    d.Click(SkyPixel);       // click on frame 5
    ASSERT_EQ(d.events.size(), 2u);

    const RayEvent& hit = d.events[0];
    EXPECT_EQ(hit.frame, 3);
    EXPECT_EQ(hit.source, RayEvent::Source::Mouse);
    EXPECT_STREQ(RayEventSourceName(hit.source), "mouse");
    EXPECT_EQ(hit.mousePixel, pixel);
    const Ray expected = CollisionDetection::BuildRayFromMouse(d.game.GetWorld().GetMainCamera(),
                                                               pixel + Vector2(0.5f, 0.5f), Screen);
    EXPECT_TRUE(Near(hit.ray.GetPosition(), expected.GetPosition(), 1e-6f));
    EXPECT_TRUE(Near(hit.ray.GetDirection(), expected.GetDirection(), 1e-6f));
    EXPECT_EQ(hit.layerMask, TutorialGame::MaskChoices()[0].mask);
    EXPECT_FALSE(hit.hitFromInside);
    EXPECT_GT(hit.maxDistance, 1e30f);
    ASSERT_TRUE(hit.hit);
    EXPECT_EQ(hit.objectName, "cube-0-4");
    EXPECT_EQ(hit.objectID, cube->GetWorldID());
    EXPECT_EQ(hit.objectLayer, GameLayer::Cubes);
    EXPECT_EQ(hit.collision.node, nullptr);
    EXPECT_GT(hit.collision.rayDistance, 0.0f);
    EXPECT_TRUE(Near(hit.ray.PointAt(hit.collision.rayDistance), hit.collision.collidedAt, 1e-3f));

    const RayEvent& miss = d.events[1];
    EXPECT_EQ(miss.frame, 5);
    EXPECT_EQ(miss.mousePixel, SkyPixel);
    EXPECT_FALSE(miss.hit);
    EXPECT_EQ(miss.objectID, -1);
    EXPECT_TRUE(miss.objectName.empty());
    ASSERT_NE(d.game.GetLastRayEvent(), nullptr);
    EXPECT_EQ(d.game.GetLastRayEvent()->frame, 5);
    EXPECT_TRUE(d.game.TakeRayEvents().empty());  // taken once, gone
}
