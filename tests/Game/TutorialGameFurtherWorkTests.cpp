// TutorialGame's Further Work and the rest of its keys: sight rays (K), layer masks (M), the camera
// lock (L) and the resets (F1, F2), driven through GameLoop as TutorialGameTests.cpp is.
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

// ---- Sight rays (Further Work 2) ---------------------------------------------------------------

TEST_F(TutorialGameTest, K_CastsAlongForward_IgnoresSelf_MarksSeenMagenta_RestoresPrevious) {
    //   obb-2-4 ---forward (-Z of its model matrix)---> seen (magenta)
    // then the OBB is turned to face plain -Z and K again: the new object seen turns magenta and
    // the old one gets its own colour back.
    Driver d;
    GameObject* obb = d.Find("obb-2-4");
    ASSERT_NE(obb, nullptr);
    d.Tap(KeyboardKeys::Q);
    d.Click(PixelOf(d.game.GetWorld(), *obb));
    ASSERT_EQ(d.game.GetSelectedObject(), obb);
    d.events.clear();

    // The oracle, before K: the ray along the OBB's -Z column through the world, the OBB ignored.
    const Matrix4& m = obb->GetTransform().GetMatrix();
    const Vector4 z = m.GetColumn(2);
    const Vector3 forward = Vector3(-z.x, -z.y, -z.z).Normalised();
    const Ray expectedRay(obb->GetTransform().GetPosition(), forward);
    RaycastSettings ignoreSelf;
    ignoreSelf.ignore.push_back(obb);
    RayCollision expected;
    ASSERT_TRUE(d.game.GetWorld().RaycastClosest(expectedRay, expected, ignoreSelf));
    GameObject* seen = static_cast<GameObject*>(expected.node);
    ASSERT_NE(seen, obb);
    const Vector4 seenOwnColour = seen->GetColour();

    d.Tap(KeyboardKeys::K);
    ASSERT_EQ(d.events.size(), 1u);
    const RayEvent& sight = d.events[0];
    EXPECT_EQ(sight.source, RayEvent::Source::Sight);
    EXPECT_TRUE(Near(sight.ray.GetPosition(), expectedRay.GetPosition(), 1e-5f));
    EXPECT_TRUE(Near(sight.ray.GetDirection(), forward, 1e-5f));
    ASSERT_TRUE(sight.hit);
    EXPECT_EQ(sight.objectName, seen->GetName());
    EXPECT_NEAR(sight.collision.rayDistance, expected.rayDistance, 1e-5f);
    EXPECT_EQ(d.game.GetSeenObject(), seen);
    EXPECT_EQ(seen->GetColour(), TutorialGame::SeenColour);
    EXPECT_EQ(obb->GetColour(), TutorialGame::SelectedColour);
    EXPECT_TRUE(d.HasText("Sees: " + seen->GetName()));
    ASSERT_FALSE(Debug::GetDebugLines().empty());
    EXPECT_TRUE(Near(Debug::GetDebugLines().back().start, sight.ray.GetPosition(), 1e-5f));
    EXPECT_TRUE(Near(Debug::GetDebugLines().back().end, sight.collision.collidedAt, 1e-5f));
    EXPECT_EQ(Debug::GetDebugLines().back().colour, TutorialGame::SeenColour);

    obb->GetTransform().SetOrientation(Quaternion());
    d.Tap(KeyboardKeys::K);
    GameObject* seenNow = d.game.GetSeenObject();
    ASSERT_NE(seenNow, nullptr);
    ASSERT_NE(seenNow, seen) << "turning the OBB should change what it sees";
    EXPECT_EQ(seenNow->GetColour(), TutorialGame::SeenColour);
    EXPECT_EQ(seen->GetColour(), seenOwnColour);
    EXPECT_EQ(d.game.GetSelectedObject(), obb);
}

TEST_F(TutorialGameTest, K_StartsInsideTheSelectedSphere_IgnoresIt) {
    // (sphere-0-1)--2.5-->(sphere-0-0): the ray starts at the selected sphere's centre.
    Driver d;
    d.Tap(KeyboardKeys::Q);
    d.Click(PixelOf(d.game.GetWorld(), *d.Find("sphere-0-1")));
    d.Tap(KeyboardKeys::K);
    ASSERT_NE(d.game.GetLastRayEvent(), nullptr);
    EXPECT_EQ(d.game.GetLastRayEvent()->objectName, "sphere-0-0");
    EXPECT_NEAR(d.game.GetLastRayEvent()->collision.rayDistance, 2.5f, 1e-4f);
}

TEST_F(TutorialGameTest, K_WithNothingSelected_CastsNothing) {
    Driver d;
    d.Tap(KeyboardKeys::Q);
    d.Tap(KeyboardKeys::K);
    EXPECT_TRUE(d.events.empty());
    EXPECT_EQ(d.game.GetSeenObject(), nullptr);
}

TEST_F(TutorialGameTest, SelectingAnotherObject_ClearsTheSeenOne) {
    // obb-2-4 sees X (magenta); a click on another object: X gets its own colour, nothing seen.
    Driver d;
    d.Tap(KeyboardKeys::Q);
    d.Click(PixelOf(d.game.GetWorld(), *d.Find("obb-2-4")));
    d.Tap(KeyboardKeys::K);
    GameObject* seen = d.game.GetSeenObject();
    ASSERT_NE(seen, nullptr);
    d.Click(PixelOf(d.game.GetWorld(), *d.Find("sphere-0-7")));
    EXPECT_EQ(d.game.GetSeenObject(), nullptr);
    EXPECT_NE(seen->GetColour(), TutorialGame::SeenColour);
    EXPECT_NE(seen->GetColour(), TutorialGame::SelectedColour);
    for (const auto& t : d.text) EXPECT_NE(t.text.rfind("Sees:", 0), 0u) << t.text;
}

// ---- Layers (Further Work 1) -------------------------------------------------------------------

TEST_F(TutorialGameTest, M_CyclesTheMaskChoices_AndTheHelpTextNamesTheMask) {
    // all -> no spheres -> cubes only -> spheres only -> no floor -> all.
    Driver d;
    const auto& choices = TutorialGame::MaskChoices();
    ASSERT_EQ(choices.size(), 5u);
    for (size_t i = 0; i <= choices.size(); ++i) {
        const auto& expected = choices[i % choices.size()];
        EXPECT_STREQ(d.game.GetMouseMask().name, expected.name);
        EXPECT_EQ(d.game.GetMouseMask().mask, expected.mask);
        d.Frame();
        EXPECT_TRUE(d.HasText(std::string("Mouse ray layers (M): ") + expected.name)) << expected.name;
        d.Tap(KeyboardKeys::M);
    }
}

TEST_F(TutorialGameTest, NoSpheresMask_ClicksThroughASphere_ToTheCubeBehind) {
    //   camera ---> (sphere-8-9) --2.5--> [cube-8-8]   (camera on the column's axis, looking -Z)
    Driver d;
    d.game.GetWorld().GetMainCamera().SetPosition(Vector3(28, 10, 51.5f)).SetPitch(0).SetYaw(0);
    GameObject* sphere = d.Find("sphere-8-9");
    GameObject* cube = d.Find("cube-8-8");
    const Vector2 centre = PixelOf(d.game.GetWorld(), *sphere);
    d.Tap(KeyboardKeys::Q);
    d.Click(centre);
    EXPECT_EQ(d.game.GetSelectedObject(), sphere);
    d.Tap(KeyboardKeys::M);
    ASSERT_STREQ(d.game.GetMouseMask().name, "no spheres");
    d.Click(centre);
    EXPECT_EQ(d.game.GetSelectedObject(), cube);
    ASSERT_FALSE(d.events.empty());
    EXPECT_EQ(d.events.back().layerMask, TutorialGame::MaskChoices()[1].mask);
    EXPECT_NEAR(d.events.back().collision.rayDistance, 22.4f, 1e-3f);  // 51.4 (near plane) - 29 (cube face)
}

// ---- Camera lock, resets -----------------------------------------------------------------------

TEST_F(TutorialGameTest, L_LocksTheCameraToTheSelection_ItFollowsAndLooksAtIt_LAgainUnlocks) {
    //   camera = object + (0, 14, 20), looking at the object: it projects to the screen centre.
    Driver d;
    GameObject* capsule = d.Find("capsule-1-7");
    d.Tap(KeyboardKeys::Q);
    d.Click(PixelOf(d.game.GetWorld(), *capsule));
    d.Tap(KeyboardKeys::L);
    ASSERT_EQ(d.game.GetLockedObject(), capsule);
    const Camera& cam = d.game.GetWorld().GetMainCamera();
    EXPECT_TRUE(Near(cam.GetPosition(), capsule->GetTransform().GetPosition() + Vector3(0, 14, 20), 1e-4f));
    Vector2 onScreen = Project(cam, capsule->GetTransform().GetPosition());
    EXPECT_NEAR(onScreen.x, Screen.x * 0.5f, 0.5f);
    EXPECT_NEAR(onScreen.y, Screen.y * 0.5f, 0.5f);
    EXPECT_TRUE(d.HasText("Press L to unlock object!"));

    // The object moves: the camera moves with it and still looks at it.
    capsule->GetTransform().SetPosition(Vector3(-20, 5, 0));
    d.Frame();
    EXPECT_TRUE(Near(cam.GetPosition(), Vector3(-20, 19, 20), 1e-4f));
    onScreen = Project(cam, capsule->GetTransform().GetPosition());
    EXPECT_NEAR(onScreen.x, Screen.x * 0.5f, 0.5f);
    EXPECT_NEAR(onScreen.y, Screen.y * 0.5f, 0.5f);

    d.Tap(KeyboardKeys::L);
    EXPECT_EQ(d.game.GetLockedObject(), nullptr);
    EXPECT_TRUE(d.HasText("Press L to lock selected object!"));
    capsule->GetTransform().SetPosition(Vector3(30, 5, 0));
    d.Frame();
    EXPECT_TRUE(Near(cam.GetPosition(), Vector3(-20, 19, 20), 1e-4f));  // stays where it was
}

TEST_F(TutorialGameTest, L_WithNothingSelected_LocksNothing) {
    Driver d;
    d.Tap(KeyboardKeys::Q);
    d.Tap(KeyboardKeys::L);
    EXPECT_EQ(d.game.GetLockedObject(), nullptr);
    EXPECT_EQ(d.game.GetWorld().GetMainCamera().GetPosition(), Vector3(-60, 40, 60));
}

TEST_F(TutorialGameTest, F1_RebuildsTheWorld_SelectionAndLockCleared) {
    // Select + lock + sight, then F1: a fresh world of the same names, nothing selected or seen.
    Driver d;
    std::vector<std::string> before;
    for (const auto& o : d.game.GetWorld().GetObjects()) before.push_back(o->GetName());
    d.Tap(KeyboardKeys::Q);
    d.Click(PixelOf(d.game.GetWorld(), *d.Find("obb-2-4")));
    d.Tap(KeyboardKeys::K);
    d.Tap(KeyboardKeys::L);
    ASSERT_NE(d.game.GetLockedObject(), nullptr);
    d.Tap(KeyboardKeys::F1);
    EXPECT_EQ(d.game.GetSelectedObject(), nullptr);
    EXPECT_EQ(d.game.GetSeenObject(), nullptr);
    EXPECT_EQ(d.game.GetLockedObject(), nullptr);
    std::vector<std::string> after;
    for (const auto& o : d.game.GetWorld().GetObjects()) {
        after.push_back(o->GetName());
        EXPECT_NE(o->GetColour(), TutorialGame::SelectedColour) << o->GetName();
        EXPECT_NE(o->GetColour(), TutorialGame::SeenColour) << o->GetName();
    }
    EXPECT_EQ(after, before);
    EXPECT_TRUE(d.game.InSelectionMode());  // the mode is not part of the world
    d.Click(PixelOf(d.game.GetWorld(), *d.Find("obb-2-4")));  // the new objects can be picked
    EXPECT_EQ(d.game.GetSelectedObject(), d.Find("obb-2-4"));
}

TEST_F(TutorialGameTest, F2_ResetsTheCamera) {
    // Fly and turn, then F2: the tutorial's camera again.
    Driver d;
    d.Frame([](InputState& in) {
        in.keyboard.SetKeyState(KeyboardKeys::W, true);
        in.mouse.AddMotion(Vector2(100, 50));
    });
    d.Frame([](InputState& in) { in.keyboard.SetKeyState(KeyboardKeys::W, false); });
    ASSERT_NE(d.game.GetWorld().GetMainCamera().GetPosition(), Vector3(-60, 40, 60));
    d.Tap(KeyboardKeys::F2);
    const Camera& cam = d.game.GetWorld().GetMainCamera();
    EXPECT_EQ(cam.GetPosition(), Vector3(-60, 40, 60));
    EXPECT_FLOAT_EQ(cam.GetPitch(), -15.0f);
    EXPECT_FLOAT_EQ(cam.GetYaw(), 315.0f);
}

// ---- Camera mode -------------------------------------------------------------------------------

TEST_F(TutorialGameTest, W_MovesAlongTheYawedForward_At100UnitsPerSecond) {
    //   yaw 315: forward (-sin 315, 0, -cos 315) = (0.707, 0, -0.707); 60 frames = 1 s = 100 units.
    Driver d;
    d.Frame([](InputState& in) { in.keyboard.SetKeyState(KeyboardKeys::W, true); });
    d.Frames(59);
    const Vector3 expected = Vector3(-60, 40, 60) + TutorialGameTests::YawedForward(315.0f) * 100.0f;
    EXPECT_TRUE(Near(d.game.GetWorld().GetMainCamera().GetPosition(), expected, 1e-3f));
    EXPECT_FLOAT_EQ(d.game.GetWorld().GetMainCamera().GetPitch(), -15.0f);  // pitch does not tilt the motion
}

TEST_F(TutorialGameTest, SelectMode_KeysDoNotMoveTheCamera) {
    // Q, then W for 30 frames: the camera stays (the tutorial updates it in camera mode only).
    Driver d;
    d.Tap(KeyboardKeys::Q);
    d.Frame([](InputState& in) {
        in.keyboard.SetKeyState(KeyboardKeys::W, true);
        in.mouse.AddMotion(Vector2(100, 100));
    });
    d.Frames(29);
    EXPECT_EQ(d.game.GetWorld().GetMainCamera().GetPosition(), Vector3(-60, 40, 60));
    EXPECT_FLOAT_EQ(d.game.GetWorld().GetMainCamera().GetYaw(), 315.0f);
}

TEST_F(TutorialGameTest, MouseMotion_Turns_PitchClamped_YawWrapped) {
    // Motion (dx, dy) raw counts turns yaw by -0.07 dx and pitch by -0.07 dy degrees.
    Driver d;
    const Camera& cam = d.game.GetWorld().GetMainCamera();
    d.Frame([](InputState& in) { in.mouse.AddMotion(Vector2(100, 0)); });  // yaw 315 - 7 = 308
    EXPECT_NEAR(cam.GetYaw(), 308.0f, 1e-3f);
    d.Frame([](InputState& in) { in.mouse.AddMotion(Vector2(-1000, 0)); });  // 308 + 70 = 378 -> 18
    EXPECT_NEAR(cam.GetYaw(), 18.0f, 1e-3f);
    d.Frame([](InputState& in) { in.mouse.AddMotion(Vector2(500, 0)); });  // 18 - 35 = -17 -> 343
    EXPECT_NEAR(cam.GetYaw(), 343.0f, 1e-3f);
    EXPECT_GE(cam.GetYaw(), 0.0f);
    EXPECT_LT(cam.GetYaw(), 360.0f);

    d.Frame([](InputState& in) { in.mouse.AddMotion(Vector2(0, -5000)); });  // -15 + 350 -> 90
    EXPECT_FLOAT_EQ(cam.GetPitch(), 90.0f);
    d.Frame([](InputState& in) { in.mouse.AddMotion(Vector2(0, 10000)); });  // 90 - 700 -> -90
    EXPECT_FLOAT_EQ(cam.GetPitch(), -90.0f);
    d.Frame([](InputState& in) { in.mouse.AddMotion(Vector2(0, -100)); });  // -90 + 7 = -83
    EXPECT_NEAR(cam.GetPitch(), -83.0f, 1e-3f);
}

TEST_F(TutorialGameTest, AfterFlying_AClickSelectsWhatIsUnderTheCursor) {
    // Fly 50 units forward and turn; the projected centre of an object in the new view picks it.
    Driver d;
    d.Frame([](InputState& in) { in.keyboard.SetKeyState(KeyboardKeys::W, true); });
    d.Frames(29);
    d.Frame([](InputState& in) {
        in.keyboard.SetKeyState(KeyboardKeys::W, false);
        in.mouse.AddMotion(Vector2(200, 300));
    });
    d.Tap(KeyboardKeys::Q);
    GameObject* target = d.Find("cube-7-0");
    const Vector2 pixel = PixelOf(d.game.GetWorld(), *target);
    EXPECT_TRUE(pixel.x >= 0 && pixel.x < Screen.x && pixel.y >= 0 && pixel.y < Screen.y);
    d.Click(pixel);
    EXPECT_EQ(d.game.GetSelectedObject(), target);
}
