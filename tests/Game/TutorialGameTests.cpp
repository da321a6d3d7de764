// TutorialGame without GL: the world it builds, the camera, and each key and click, driven frame
// by frame through GameLoop as the demo is (set the input, GameLoop::Step, start the next input
// frame). Pixels are found, not guessed: an object's centre is
// projected with the camera's matrices and the pick is confirmed with BuildRayFromMouse +
// RaycastClosest before a test relies on it. The window is 640x360 throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "CollisionDetection.h"
#include "Debug.h"
#include "GameLoop.h"
#include "TutorialGame.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace TutorialGameTests {
    constexpr float Dt = 1.0f / 60.0f;
    const Vector2 Screen(640.0f, 360.0f);

    // A game and its input, stepped one frame at a time. The debug text of the latest frame is
    // kept (Debug drops text when the frame ends), and every ray event is collected.
    struct Driver {
        TutorialGame game;
        GameLoop loop;  // a run: Debug starts empty
        InputState input;
        std::vector<RayEvent> events;
        std::vector<Debug::DebugStringEntry> text;  // the latest frame's text
        std::vector<Debug::DebugLineEntry> lines;   // the latest frame's lines, before ageing

        explicit Driver(unsigned seed = 1234) : game(seed), loop(game, Screen) {}

        void Frame(const std::function<void(InputState&)>& change = {}) {
            if (change) change(input);
            for (const RayEvent& e : loop.Step(Dt, input)) events.push_back(e);
            text = Debug::GetDebugStrings();
            lines = Debug::GetDebugLines();
            input.UpdateFrameState();
        }
        void Frames(int n) {
            for (int i = 0; i < n; ++i) Frame();
        }
        // Key down for one frame, up the next.
        void Tap(KeyboardKeys key) {
            Frame([&](InputState& in) { in.keyboard.SetKeyState(key, true); });
            Frame([&](InputState& in) { in.keyboard.SetKeyState(key, false); });
        }
        // Pointer to `pixel`, left button down for one frame, up the next.
        void Click(const Vector2& pixel) {
            Frame([&](InputState& in) {
                in.mouse.SetAbsolutePosition(pixel);
                in.mouse.SetButtonState(MouseButtons::LEFT, true);
            });
            Frame([](InputState& in) { in.mouse.SetButtonState(MouseButtons::LEFT, false); });
        }
        bool HasText(const std::string& s) const {
            for (const auto& t : text) {
                if (t.text == s) return true;
            }
            return false;
        }
        GameObject* Find(const std::string& name) const {
            for (const auto& o : game.GetWorld().GetObjects()) {
                if (o->GetName() == name) return o.get();
            }
            return nullptr;
        }
    };

    // Where `p` lands on the screen, in window pixels (top-left origin, not rounded).
    Vector2 Project(const Camera& cam, const Vector3& p) {
        const Matrix4 viewProj = cam.BuildProjectionMatrix(Screen.x / Screen.y) * cam.BuildViewMatrix();
        const Vector4 clip = viewProj * Vector4(p, 1.0f);
        return Vector2((clip.x / clip.w + 1.0f) * 0.5f * Screen.x, (1.0f - clip.y / clip.w) * 0.5f * Screen.y);
    }

    // What a click on `pixel` would hit with `mask`, by the game's own rule (the ray through the
    // pixel's centre): the object, or null.
    GameObject* Pick(const GameWorld& world, const Vector2& pixel, LayerMask mask = DefaultRaycastLayers) {
        const Ray ray = CollisionDetection::BuildRayFromMouse(world.GetMainCamera(), pixel + Vector2(0.5f, 0.5f), Screen);
        RaycastSettings settings;
        settings.layerMask = mask;
        RayCollision hit;
        return world.RaycastClosest(ray, hit, settings) ? static_cast<GameObject*>(hit.node) : nullptr;
    }

    // The pixel holding `o`'s projected centre, checked to pick `o`.
    Vector2 PixelOf(const GameWorld& world, const GameObject& o) {
        const Vector2 c = Project(world.GetMainCamera(), o.GetTransform().GetPosition());
        const Vector2 pixel(std::floor(c.x), std::floor(c.y));
        EXPECT_EQ(Pick(world, pixel), &o) << "the centre pixel of " << o.GetName() << " does not pick it";
        return pixel;
    }

    // A pixel of the sky (top-left corner): no object there.
    const Vector2 SkyPixel(5.0f, 5.0f);

    Vector3 YawedForward(float yawDegrees) {
        const float r = yawDegrees * 3.14159265358979f / 180.0f;
        return Vector3(-std::sin(r), 0.0f, -std::cos(r));
    }

    bool Near(const Vector3& a, const Vector3& b, float tol) {
        return std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol && std::fabs(a.z - b.z) <= tol;
    }

    // The tests' fixture; each Driver starts a run (GameLoop), which empties Debug.
    using TutorialGameTest = ::testing::Test;
}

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
    EXPECT_EQ(game.MissingAssets(), "/nonexistent-assets/Meshes/torus.obj: cannot read: No such file or directory");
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
