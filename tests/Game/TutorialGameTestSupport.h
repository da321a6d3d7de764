#pragma once
// Shared by the TutorialGame tests (TutorialGameTests.cpp, TutorialGameFurtherWorkTests.cpp): a game
// stepped frame by frame through GameLoop as the demo is, and pixels found by projecting an object's
// centre and confirming the pick with BuildRayFromMouse + RaycastClosest. The window is 640x360.
#include "CollisionDetection.h"
#include "Debug.h"
#include "GameLoop.h"
#include "TutorialGame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace TutorialGameTests {
    using namespace NCL;
    using namespace NCL::CSC8503;
    using namespace NCL::Maths;

    inline constexpr float Dt = 1.0f / 60.0f;
    inline const Vector2 Screen(640.0f, 360.0f);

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
    inline Vector2 Project(const Camera& cam, const Vector3& p) {
        const Matrix4 viewProj = cam.BuildProjectionMatrix(Screen.x / Screen.y) * cam.BuildViewMatrix();
        const Vector4 clip = viewProj * Vector4(p, 1.0f);
        return Vector2((clip.x / clip.w + 1.0f) * 0.5f * Screen.x, (1.0f - clip.y / clip.w) * 0.5f * Screen.y);
    }

    // What a click on `pixel` would hit with `mask`, by the game's own rule (the ray through the
    // pixel's centre): the object, or null.
    inline GameObject* Pick(const GameWorld& world, const Vector2& pixel, LayerMask mask = DefaultRaycastLayers) {
        const Ray ray = CollisionDetection::BuildRayFromMouse(world.GetMainCamera(), pixel + Vector2(0.5f, 0.5f), Screen);
        RaycastSettings settings;
        settings.layerMask = mask;
        RayCollision hit;
        return world.RaycastClosest(ray, hit, settings) ? static_cast<GameObject*>(hit.node) : nullptr;
    }

    // The pixel holding `o`'s projected centre, checked to pick `o`.
    inline Vector2 PixelOf(const GameWorld& world, const GameObject& o) {
        const Vector2 c = Project(world.GetMainCamera(), o.GetTransform().GetPosition());
        const Vector2 pixel(std::floor(c.x), std::floor(c.y));
        EXPECT_EQ(Pick(world, pixel), &o) << "the centre pixel of " << o.GetName() << " does not pick it";
        return pixel;
    }

    // A pixel of the sky (top-left corner): no object there.
    inline const Vector2 SkyPixel(5.0f, 5.0f);

    inline Vector3 YawedForward(float yawDegrees) {
        const float r = yawDegrees * 3.14159265358979f / 180.0f;
        return Vector3(-std::sin(r), 0.0f, -std::cos(r));
    }

    inline bool Near(const Vector3& a, const Vector3& b, float tol) {
        return std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol && std::fabs(a.z - b.z) <= tol;
    }

    // The tests' fixture; each Driver starts a run (GameLoop), which empties Debug.
    using TutorialGameTest = ::testing::Test;
}
