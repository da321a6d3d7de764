// Every `expect distance` of tests/Scripts/*.txt derived apart from the engine's ray code
// (PlainHits.h): the camera's matrices and the mouse ray from GLM (glm::perspective,
// glm::unProject, glm::lookAt), the hits from plain formulas (sphere quadratic, box slabs, capsule
// as a cylinder quadratic and two cap spheres) on the poses and volumes of the world the scripts run in (TutorialGame's
// default grid: centres (3.5 x, 10, 3.5 z), spheres of radius 1, cubes and OBBs of half size 1,
// capsules of half height 1.5 and radius 0.75, the floor box of half size (100, 2, 100) at
// (0, -2, 0)), brute force over every object. Each case also checks that its script still holds
// the `expect distance` line it derives. The scripts' comments quote these tests.
//   near-plane point of the pixel's centre --t--> first surface of the named object
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "PlainHits.h"
#include "TutorialGame.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

namespace ScriptDistanceTests {
    using namespace PlainHits;

    bool SkipSpheres(const GameObject& o, const std::string&) { return o.GetName().rfind("sphere-", 0) == 0; }
    bool SkipNamed(const GameObject& o, const std::string& name) { return o.GetName() == name; }

    const GameObject& Named(const GameWorld& world, const std::string& name) {
        for (const auto& o : world.GetObjects()) {
            if (o->GetName() == name) return *o;
        }
        ADD_FAILURE() << "no object " << name;
        return *world.GetObjects().front();
    }

    // tests/Scripts/<script> holds the line `text` exactly `count` times.
    void ExpectScriptLine(const std::string& script, const std::string& text, int count = 1) {
        std::ifstream in(std::string(NCL_TEST_SCRIPT_DIR) + "/" + script);
        int found = 0;
        for (std::string s; std::getline(in, s);) found += s == text;
        EXPECT_EQ(found, count) << script << ": '" << text << "'";
    }

    // The sight ray (K): from the object's centre along its forward, orientation * (0, 0, -1).
    GRay SightRay(const GameObject& o) {
        const Quaternion q = o.GetTransform().GetOrientation();
        return {G(o.GetTransform().GetPosition()), glm::normalize(glm::dquat(q.w, q.x, q.y, q.z) * glm::dvec3(0, 0, -1))};
    }
}

using namespace ScriptDistanceTests;

TEST(ScriptDistance, GoldenTxt_Obb24From_Camera_m8_22_36) {
    // camera (-8, 22, 36) pitch -25 yaw 318, pixel (266, 175): obb-2-4 (yawed and tilted).
    TutorialGame game;
    const Hit h = Nearest(game.GetWorld(), MouseRay(View(Vector3(-8, 22, 36), -25, 318), 266, 175), nullptr, "");
    EXPECT_EQ(h.name, "obb-2-4");
    EXPECT_NEAR(h.t, 27.637, 0.001);
    std::printf("golden.txt: %s at %.4f\n", h.name.c_str(), h.t);
    ExpectScriptLine("golden.txt", "expect distance 27.637 0.001");
}

TEST(ScriptDistance, LayersTxt_Sphere89ThenCube88) {
    // camera (28, 10, 51.5) looking down -Z along column 8: sphere-8-9 at z = 31.5, cube-8-8 at 28.
    TutorialGame game;
    const GRay r = MouseRay(View(Vector3(28, 10, 51.5f), 0, 0), 320, 180);
    const Hit all = Nearest(game.GetWorld(), r, nullptr, "");
    EXPECT_EQ(all.name, "sphere-8-9");
    EXPECT_NEAR(all.t, 18.9005, 0.001);
    const Hit noSpheres = Nearest(game.GetWorld(), r, SkipSpheres, "");
    EXPECT_EQ(noSpheres.name, "cube-8-8");
    EXPECT_NEAR(noSpheres.t, 22.4, 0.001);
    std::printf("layers.txt: %s at %.4f, %s at %.4f\n", all.name.c_str(), all.t, noSpheres.name.c_str(), noSpheres.t);
    ExpectScriptLine("layers.txt", "expect distance 18.9005 0.001");
    ExpectScriptLine("layers.txt", "expect distance 22.4 0.001");
}

TEST(ScriptDistance, LockTxt_Capsule17FromTheLockCamera) {
    // The lock's camera: 14 up and 20 back (+Z) from capsule-1-7 at (3.5, 10, 24.5), looking at
    // it (glm::lookAt); pixel (320, 180).
    TutorialGame game;
    const glm::dvec3 target = G(Named(game.GetWorld(), "capsule-1-7").GetTransform().GetPosition());
    const glm::dmat4 view = glm::lookAt(target + glm::dvec3(0, 14, 20), target, glm::dvec3(0, 1, 0));
    const Hit h = Nearest(game.GetWorld(), MouseRay(view, 320, 180), nullptr, "");
    EXPECT_EQ(h.name, "capsule-1-7");
    EXPECT_NEAR(h.t, 23.4172, 0.001);
    std::printf("lock.txt: %s at %.4f\n", h.name.c_str(), h.t);
    ExpectScriptLine("lock.txt", "expect distance 23.4172 0.001", 2);
}

TEST(ScriptDistance, OneRayPerClickTxt_Cube04FromTheDefaultCamera) {
    // The default camera (-60, 40, 60) pitch -15 yaw 315, pixel (373, 231): cube-0-4.
    TutorialGame game;
    const Hit h = Nearest(game.GetWorld(), MouseRay(View(Vector3(-60, 40, 60), -15, 315), 373, 231), nullptr, "");
    EXPECT_EQ(h.name, "cube-0-4");
    EXPECT_NEAR(h.t, 79.8785, 0.001);
    std::printf("one-ray-per-click.txt: %s at %.4f\n", h.name.c_str(), h.t);
    ExpectScriptLine("one-ray-per-click.txt", "expect distance 79.8785 0.001");
}

TEST(ScriptDistance, SightTxt_SightRaysFromObb24AndSphere01) {
    // K from obb-2-4's centre along its forward, itself ignored: cube-3-6. From sphere-0-1 at
    // (0, 10, 3.5) along -Z: sphere-0-0 at (0, 10, 0), 3.5 - 1 = 2.5.
    TutorialGame game;
    const Hit obb = Nearest(game.GetWorld(), SightRay(Named(game.GetWorld(), "obb-2-4")), SkipNamed, "obb-2-4");
    EXPECT_EQ(obb.name, "cube-3-6");
    EXPECT_NEAR(obb.t, 6.672, 0.005);
    const Hit sphere = Nearest(game.GetWorld(), SightRay(Named(game.GetWorld(), "sphere-0-1")), SkipNamed, "sphere-0-1");
    EXPECT_EQ(sphere.name, "sphere-0-0");
    EXPECT_NEAR(sphere.t, 3.5 - 1.0, 1e-9);
    std::printf("sight.txt: %s at %.4f, %s at %.4f\n", obb.name.c_str(), obb.t, sphere.name.c_str(), sphere.t);
    ExpectScriptLine("sight.txt", "expect distance 6.672 0.005");
    ExpectScriptLine("sight.txt", "expect distance 2.5 0.001");
}
