// Scene files (SceneFile.h): the shipped scenes load, the default one is the seeded world, and
// every rule fails with the place and the rule. Pictures: none; the scenes as text or files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "MeshVolume.h"
#include "SceneFile.h"
#include "SceneJson.h"
#include "TutorialGame.h"

namespace SceneFileTests {
    using namespace NCL::CSC8503;
    using namespace NCL::Maths;
    namespace fs = std::filesystem;

    const fs::path kScenes = fs::path(NCL_ASSET_DIR) / "Scenes";

    std::string ErrorOf(const std::string& text) {
        return ParseScene(text, "s.json", kScenes).error;
    }

    TEST(SceneFile, ShippedScenes_Load) {
        // default.json: the 10 x 10 grid, the floor and the torus (102); the forest: ground and 9
        // capsules; the maze: ground, two uses of maze.obj, the goal and the torus.
        const std::pair<const char*, std::size_t> scenes[] = {
            {"default.json", 102}, {"capsule-forest.json", 10}, {"mesh-maze.json", 5}};
        for (const auto& [name, count] : scenes) {
            const SceneLoadResult r = LoadSceneFile(kScenes / name);
            ASSERT_TRUE(r.Ok()) << r.error;
            EXPECT_EQ(r.scene.objects.size(), count) << name;
        }
        const SceneLoadResult maze = LoadSceneFile(kScenes / "mesh-maze.json");
        ASSERT_TRUE(maze.Ok());
        // One OBJ read once, shared by both objects that name it.
        EXPECT_EQ(maze.scene.objects[1].volume.mesh, maze.scene.objects[2].volume.mesh);
        EXPECT_TRUE(maze.scene.objects[2].volume.cullBackFaces);
        EXPECT_EQ(maze.scene.objects[1].volume.obj, (kScenes / ".." / "Meshes" / "maze.obj").lexically_normal().string());
    }

    // Same structure, strings and flags; numbers within 8 float ulps (|a - b| <= 8 * 2^-23 *
    // max(|a|, |b|), or both below 1e-30). The seeded world's rotations come from sinf/cosf/acosf,
    // whose last bit may differ between builds (the asan preset's -O1 against -O2); the file is
    // a dump of the -O2 build, and the round-trip tests compare exactly.
    ::testing::AssertionResult SameWithinUlps(const nlohmann::json& a, const nlohmann::json& b, const std::string& at) {
        if (a.is_number() && b.is_number()) {
            const double x = a.get<double>(), y = b.get<double>();
            const double scale = std::max(std::fabs(x), std::fabs(y));
            if (std::fabs(x - y) <= 8.0 * std::ldexp(1.0, -23) * scale || scale < 1e-30) {
                return ::testing::AssertionSuccess();
            }
            return ::testing::AssertionFailure() << at << ": " << x << " against " << y;
        }
        if (a.type() != b.type() || a.size() != b.size()) {
            return ::testing::AssertionFailure() << at << ": " << a.dump().substr(0, 200) << " against " << b.dump().substr(0, 200);
        }
        if (a.is_object()) {
            for (auto it = a.begin(); it != a.end(); ++it) {
                if (!b.contains(it.key())) {
                    return ::testing::AssertionFailure() << at << "/" << it.key() << " missing";
                }
                if (auto r = SameWithinUlps(it.value(), b.at(it.key()), at + "/" + it.key()); !r) {
                    return r;
                }
            }
            return ::testing::AssertionSuccess();
        }
        if (a.is_array()) {
            for (size_t i = 0; i < a.size(); ++i) {
                if (auto r = SameWithinUlps(a[i], b[i], at + "/" + std::to_string(i)); !r) {
                    return r;
                }
            }
            return ::testing::AssertionSuccess();
        }
        if (a == b) {
            return ::testing::AssertionSuccess();
        }
        return ::testing::AssertionFailure() << at << ": " << a.dump() << " against " << b.dump();
    }

    TEST(SceneFile, DefaultScene_IsTheSeededWorld) {
        // The demo's default world is the file; the file must be TutorialGame(1234)'s world
        // (the same JSON as the seeded world's dump, numbers to the last bits of the C library's
        // trigonometry: SameWithinUlps).
        const SceneLoadResult r = LoadSceneFile(kScenes / "default.json");
        ASSERT_TRUE(r.Ok()) << r.error;
        TutorialGame seeded(1234, NCL_ASSET_DIR);
        TutorialGame fromFile(std::make_shared<const SceneDescription>(r.scene));
        SceneJsonOptions options;
        options.relativeTo = kScenes;
        options.colour = [&](const GameObject& o) { return seeded.BaseColour(o); };
        const nlohmann::json a = SceneToJson(seeded.GetWorld(), Vector2(1280, 720), options);
        options.colour = [&](const GameObject& o) { return fromFile.BaseColour(o); };
        const nlohmann::json b = SceneToJson(fromFile.GetWorld(), Vector2(1280, 720), options);
        EXPECT_TRUE(SameWithinUlps(a, b, ""));
        std::ifstream in(kScenes / "default.json");
        EXPECT_TRUE(SameWithinUlps(nlohmann::json::parse(in), a, "")) << "Assets/Scenes/default.json is not the seeded world";
    }

    TEST(SceneFile, Defaults_AreTheDocumentedOnes) {
        const SceneLoadResult r = ParseScene(R"({"objects": [{"name": "a"}]})", "s.json", kScenes);
        ASSERT_TRUE(r.Ok()) << r.error;
        const SceneObject& o = r.scene.objects[0];
        EXPECT_EQ(o.layer, 0);
        EXPECT_TRUE(o.active);
        EXPECT_EQ(o.volume.type, VolumeType::Invalid);
        EXPECT_EQ(o.scale.x, 1.0f);
        EXPECT_EQ(o.colour.w, 1.0f);
        EXPECT_EQ(o.orientation.w, 1.0f);
        EXPECT_EQ(r.scene.camera.position.x, -60.0f);   // the tutorial's camera
        EXPECT_EQ(r.scene.camera.farPlane, 500.0f);
    }

    TEST(SceneFile, Euler_IsPitchYawRollDegrees) {
        // "euler": [pitch, yaw, roll] is Quaternion::EulerAnglesToQuaternion's order: [0, 90, 0]
        // is a quarter turn about +Y, (0, sin 45, 0, cos 45).
        const SceneLoadResult r = ParseScene(R"({"objects": [{"name": "a", "euler": [0, 90, 0]}]})", "s.json", kScenes);
        ASSERT_TRUE(r.Ok()) << r.error;
        const Quaternion q = r.scene.objects[0].orientation;
        EXPECT_NEAR(q.x, 0.0f, 1e-6f);
        EXPECT_NEAR(q.y, 0.70710678f, 1e-6f);
        EXPECT_NEAR(q.z, 0.0f, 1e-6f);
        EXPECT_NEAR(q.w, 0.70710678f, 1e-6f);
    }

    TEST(SceneFile, World_TakesEveryField) {
        const SceneLoadResult r = ParseScene(
            R"({"camera": {"position": [1, 2, 3], "pitch": -30, "yaw": 45, "fov": 60, "near": 0.5, "far": 90},
                "objects": [{"name": "c", "layer": 11, "active": false, "position": [4, 5, 6], "scale": [2, 2, 2],
                             "colour": [0.5, 0.25, 0.125, 1], "volume": {"type": "Capsule", "halfHeight": 2, "radius": 0.5}}]})",
            "s.json", kScenes);
        ASSERT_TRUE(r.Ok()) << r.error;
        TutorialGame game(std::make_shared<const SceneDescription>(r.scene));
        const GameObject& o = *game.GetWorld().GetObjects().front();
        EXPECT_EQ(o.GetName(), "c");
        EXPECT_EQ(o.GetLayer(), 11);
        EXPECT_FALSE(o.IsActive());
        EXPECT_EQ(o.GetTransform().GetPosition().y, 5.0f);
        EXPECT_EQ(o.GetColour().z, 0.125f);
        ASSERT_NE(o.GetBoundingVolume(), nullptr);
        EXPECT_EQ(o.GetBoundingVolume()->type, VolumeType::Capsule);
        const Camera& c = game.GetWorld().GetMainCamera();
        EXPECT_EQ(c.GetPitch(), -30.0f);
        EXPECT_EQ(c.GetFieldOfVision(), 60.0f);
        EXPECT_EQ(c.GetFarPlane(), 90.0f);
    }

    struct ErrorCase {
        const char* text;
        const char* message;   // the whole error line
    };

    TEST(SceneFileErrors, EachRuleNamesThePointerAndTheRule) {
        const ErrorCase cases[] = {
            {R"([1])", "s.json: /: the scene must be a JSON object {\"camera\": ..., \"objects\": [...]}"},
            {R"({})", "s.json: /: needs \"objects\": [...]"},
            {R"({"objects": {}})", "s.json: /objects: must be an array, got {}"},
            {R"({"objets": []})", "s.json: /objets: unknown field 'objets' (did you mean 'objects'?)"},
            {R"({"objects": [3]})", "s.json: /objects/0: must be an object, got 3"},
            {R"({"objects": [{}]})", "s.json: /objects/0: needs a \"name\""},
            {R"({"objects": [{"name": ""}]})", "s.json: /objects/0/name: must be a string of 1 to 255 bytes, got \"\""},
            {R"({"objects": [{"name": "a", "name": "b"}]})", "s.json: /objects/0/name: duplicate field 'name'"},
            {R"({"objects": [{"name": "a"}, {"name": "b", "layer": 32}]})",
             "s.json: /objects/1/layer: must be an integer from 0 to 31, got 32"},
            {R"({"objects": [{"name": "a", "active": 1}]})", "s.json: /objects/0/active: must be true or false, got 1"},
            {R"({"objects": [{"name": "a", "position": [1, 2]}]})",
             "s.json: /objects/0/position: must be an array of 3 numbers, got [1,2]"},
            {R"({"objects": [{"name": "a", "position": [1, 2, 1e39]}]})",
             "s.json: /objects/0/position/2: is beyond float range, got 1e+39"},
            {R"({"objects": [{"name": "a", "colour": [1, 1, 2, 1]}]})",
             "s.json: /objects/0/colour/2: must be from 0 to 1, got 2"},
            {R"({"objects": [{"name": "a", "orientation": [0, 0, 0, 1], "euler": [0, 0, 0]}]})",
             "s.json: /objects/0/euler: give \"orientation\" (a quaternion) or \"euler\", not both"},
            {R"({"objects": [{"name": "a", "volume": {"type": "Spehre", "radius": 1}}]})",
             "s.json: /objects/0/volume/type: must be AABB, OBB, Sphere, Capsule or Mesh, got \"Spehre\" (did you mean 'Sphere'?)"},
            {R"({"objects": [{"name": "a", "volume": {"type": "Sphere"}}]})", "s.json: /objects/0/volume: a Sphere volume needs \"radius\""},
            {R"({"objects": [{"name": "a", "volume": {"type": "Sphere", "radius": 1, "halfHeight": 2}}]})",
             "s.json: /objects/0/volume/halfHeight: unknown field 'halfHeight'"},
            {R"({"objects": [{"name": "a", "volume": {"type": "OBB", "halfDimensions": [1, 0, 1]}}]})",
             "s.json: /objects/0/volume/halfDimensions/1: must be > 0, got 0"},
            {R"({"camera": {"pitch": 91}, "objects": []})", "s.json: /camera/pitch: must be from -90 to 90, got 91"},
            {R"({"camera": {"near": 5, "far": 4}, "objects": []})", "s.json: /camera/far: must be > near (5), got 4"},
            {R"({"camera": {"fov": 180}, "objects": []})", "s.json: /camera/fov: must be > 0 and < 180, got 180"},
            {R"({"camera": {"position": [0, 0, 0], "position": [1, 1, 1]}, "objects": []})",
             "s.json: /camera/position: duplicate field 'position'"},
            {R"({"camera": {"zoom": 2}, "objects": []})", "s.json: /camera/zoom: unknown field 'zoom'"},
            {R"({"objects": [{"name": "a", "orientation": [0.6, 0, 0, 0.6]}]})",
             "s.json: /objects/0/orientation: must be a unit quaternion [x, y, z, w] (|q| within 0.001 of 1), got |q| = 0.848528"},
            {R"({"objects": [{"name": "a~/b", "bad/key": 1}]})", "s.json: /objects/0/bad~1key: unknown field 'bad/key'"},
        };
        for (const ErrorCase& c : cases) {
            EXPECT_EQ(ErrorOf(c.text), c.message) << c.text;
        }
    }

    TEST(SceneFileErrors, SyntaxError_GivesLineAndColumn) {
        // Line 3 is `  {"name": 1,}`: nlohmann stops at the last byte it read, the `}` after the comma: column 14.
        EXPECT_EQ(ErrorOf("{\"objects\": [\n\n  {\"name\": 1,}\n]}").substr(0, 18), "s.json:3:14: synta");
        // An empty file: the end of input, line 1, column 1.
        EXPECT_EQ(ErrorOf("").substr(0, 21), "s.json:1:1: syntax er");
    }

    TEST(SceneFileErrors, AcceptedExactUnitQuaternion_WithinTolerance) {
        // |q| = 1.0005: within 0.001 of 1, accepted and normalised.
        const SceneLoadResult r =
            ParseScene(R"({"objects": [{"name": "a", "orientation": [0, 0, 0, 1.0005]}]})", "s.json", kScenes);
        ASSERT_TRUE(r.Ok()) << r.error;
        EXPECT_FLOAT_EQ(r.scene.objects[0].orientation.w, 1.0f);
    }
}
