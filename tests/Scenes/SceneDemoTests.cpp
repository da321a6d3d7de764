// Scenes through the demo (RunDemo, in-process): --dump-scene of a run started from --scene X
// reproduces X for every shipped scene; `expect image` with --update-goldens writes the golden
// and then passes; `expect pick` and `expect sees` fail with what they found.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../Game/DemoSupport.h"
#include "SceneFile.h"

namespace SceneDemoTests {
    using namespace NCL::CSC8503;
    namespace fs = std::filesystem;

    const fs::path kScenes = fs::path(NCL_ASSET_DIR) / "Scenes";

    fs::path Fresh(const std::string& name) {
        const fs::path dir = fs::path(NCL_TEST_OUTPUT_DIR) / "scene-demo" / name;
        std::error_code ec;
        fs::remove_all(dir, ec);
        fs::create_directories(dir, ec);
        return dir;
    }

    void WriteText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

    // Every value of two loaded scenes, equal to the float.
    void ExpectSameScene(const SceneDescription& a, const SceneDescription& b, const std::string& what) {
        EXPECT_EQ(a.camera.position, b.camera.position) << what;
        EXPECT_EQ(a.camera.pitch, b.camera.pitch) << what;
        EXPECT_EQ(a.camera.yaw, b.camera.yaw) << what;
        EXPECT_EQ(a.camera.fov, b.camera.fov) << what;
        EXPECT_EQ(a.camera.nearPlane, b.camera.nearPlane) << what;
        EXPECT_EQ(a.camera.farPlane, b.camera.farPlane) << what;
        ASSERT_EQ(a.objects.size(), b.objects.size()) << what;
        for (std::size_t i = 0; i < a.objects.size(); ++i) {
            const SceneObject& x = a.objects[i];
            const SceneObject& y = b.objects[i];
            const std::string at = what + " object " + std::to_string(i) + " '" + x.name + "'";
            EXPECT_EQ(x.name, y.name) << at;
            EXPECT_EQ(x.layer, y.layer) << at;
            EXPECT_EQ(x.active, y.active) << at;
            EXPECT_EQ(x.position, y.position) << at;
            EXPECT_EQ(x.orientation.x, y.orientation.x) << at;
            EXPECT_EQ(x.orientation.y, y.orientation.y) << at;
            EXPECT_EQ(x.orientation.z, y.orientation.z) << at;
            EXPECT_EQ(x.orientation.w, y.orientation.w) << at;
            EXPECT_EQ(x.scale, y.scale) << at;
            EXPECT_EQ(x.colour.x, y.colour.x) << at;
            EXPECT_EQ(x.colour.y, y.colour.y) << at;
            EXPECT_EQ(x.colour.z, y.colour.z) << at;
            EXPECT_EQ(x.colour.w, y.colour.w) << at;
            EXPECT_EQ(x.volume.type, y.volume.type) << at;
            EXPECT_EQ(x.volume.halfDimensions, y.volume.halfDimensions) << at;
            EXPECT_EQ(x.volume.radius, y.volume.radius) << at;
            EXPECT_EQ(x.volume.halfHeight, y.volume.halfHeight) << at;
            EXPECT_EQ(x.volume.obj, y.volume.obj) << at;
            EXPECT_EQ(x.volume.cullBackFaces, y.volume.cullBackFaces) << at;
        }
    }

    TEST(SceneRoundTrip, DumpOfEveryShippedScene_ReproducesIt) {
        // A run that changes nothing (one frame, no input), dumped next to nothing in particular:
        // the dump's OBJ paths are relative to the dump's own folder, and must find the same files.
        NCL_DEMO_BACKEND_OR_SKIP(backend);
        for (const char* name : {"default.json", "capsule-forest.json", "mesh-maze.json"}) {
            const fs::path dir = Fresh(std::string("round-trip-") + name);
            WriteText(dir / "wait.txt", "wait 1\n");
            DemoOptions options;
            options.script = (dir / "wait.txt").string();
            options.scene = (kScenes / name).string();
            options.outDir = (dir / "out").string();
            options.dumpScene = (dir / "dumped" / "scene.json").string();
            options.gl = backend;
            options.width = 64;
            options.height = 36;
            fs::create_directories(dir / "dumped");
            const DemoSupport::RunResult run = DemoSupport::Run(options);
            ASSERT_EQ(run.code, 0) << run.err;
            const SceneLoadResult original = LoadSceneFile(kScenes / name);
            const SceneLoadResult dumped = LoadSceneFile(options.dumpScene);
            ASSERT_TRUE(original.Ok()) << original.error;
            ASSERT_TRUE(dumped.Ok()) << dumped.error;
            ExpectSameScene(original.scene, dumped.scene, name);
            if (std::string(name) == "default.json") {
                // The default file is itself a dump: the same JSON, value for value, but for the
                // viewport (this run's 64x36) and the OBJ path (relative to another folder).
                std::ifstream a(kScenes / name), b(options.dumpScene);
                nlohmann::json ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
                ja["camera"].erase("viewport");
                jb["camera"].erase("viewport");
                for (nlohmann::json* j : {&ja, &jb}) {
                    for (auto& o : (*j)["objects"]) {
                        if (o["volume"].is_object() && o["volume"].contains("obj")) o["volume"].erase("obj");
                    }
                }
                EXPECT_EQ(ja, jb);
            }
        }
    }

    TEST(SceneDemo, UpdateGoldens_WritesTheGolden_ThenExpectImagePasses) {
        NCL_DEMO_BACKEND_OR_SKIP(backend);
        // (Under CI=true the command line refuses --update-goldens: SceneDemo.UpdateGoldensRefusedUnderCI.
        // RunDemo is given the option directly here.)
        // NCL_EXPECT_GL_DRIVER (SceneDemoSoftpipe): that driver must be the one that draws; its
        // own folder, so that the two runs of this test may go at once.
        const char* driver = std::getenv("NCL_EXPECT_GL_DRIVER");
        const fs::path dir = Fresh(std::string("update-goldens") + (driver ? std::string("-") + driver : ""));
        WriteText(dir / "image.txt", "wait 1\nexpect image goldens/first.png\n");
        DemoOptions options;
        options.script = (dir / "image.txt").string();
        options.outDir = (dir / "out").string();
        options.gl = backend;
        options.width = 160;
        options.height = 90;
        // Without a golden: the expectation fails and names the missing file; the frame is kept.
        DemoSupport::RunResult run = DemoSupport::Run(options);
        EXPECT_EQ(run.code, 1);
        if (driver) {
            EXPECT_NE(run.out.find(std::string(" ") + driver + " "), std::string::npos) << run.out;
        }
        EXPECT_NE(run.err.find("image.txt:2:1: expectation failed: "), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("first.png"), std::string::npos) << run.err;
        EXPECT_TRUE(fs::exists(dir / "out" / "first.actual.png"));
        // --update-goldens writes it, relative to the script.
        options.updateGoldens = true;
        run = DemoSupport::Run(options);
        EXPECT_EQ(run.code, 0) << run.err;
        EXPECT_TRUE(fs::exists(dir / "goldens" / "first.png"));
        EXPECT_NE(run.out.find("updated golden"), std::string::npos) << run.out;
        // Compared again: the same renderer draws the same pixels, an exact match.
        options.updateGoldens = false;
        run = DemoSupport::Run(options);
        EXPECT_EQ(run.code, 0) << run.err;
    }

    TEST(SceneDemo, ExpectPickAndSees_FailWithWhatTheyFound) {
        NCL_DEMO_BACKEND_OR_SKIP(backend);
        const fs::path dir = Fresh("pick-sees-fail");
        // The capsule forest's centre pixel shows trunk-0-0 (tests/Scripts/scene-capsule-forest.txt
        // derives it); trunk-0-0's sight ray sees trunk-0-1, not trunk-1-1.
        WriteText(dir / "s.txt", "tap Q\nclick LEFT 319 179\nexpect pick 319 179 trunk-1-0\ntap K\nexpect sees trunk-1-1\n");
        DemoOptions options;
        options.script = (dir / "s.txt").string();
        options.scene = (kScenes / "capsule-forest.json").string();
        options.outDir = (dir / "out").string();
        options.gl = backend;
        options.width = 640;
        options.height = 360;
        const DemoSupport::RunResult run = DemoSupport::Run(options);
        EXPECT_EQ(run.code, 1);
        EXPECT_NE(run.err.find("s.txt:3:1: expectation failed: the pick map at (319, 179) shows 'trunk-0-0', expected "
                               "'trunk-1-0'"),
                  std::string::npos)
            << run.err;
        EXPECT_NE(run.err.find("s.txt:5:1: expectation failed: the selection sees 'trunk-0-1', expected 'trunk-1-1'"),
                  std::string::npos)
            << run.err;
    }
}
