// RunDemo in-process: the default demo and the scripts of tests/Scripts/, checked on what they
// write (PNGs, events.jsonl, the scene dump) and how they fail (exit codes, messages naming the
// place, nothing half-written). Tests that draw run on Mesa and skip with the reason without it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "DemoSupport.h"
#include "ScriptParser.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using nlohmann::json;
namespace fs = std::filesystem;

namespace DemoRunTests {
    std::vector<std::string> ReadLines(const fs::path& file) {
        std::ifstream in(file);
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        return lines;
    }

    bool IsVec(const json& j, size_t n) {
        if (!j.is_array() || j.size() != n) return false;
        for (const auto& v : j) {
            if (!v.is_number()) return false;
        }
        return true;
    }

    // One events.jsonl line against the schema (SceneJson.h / docs/run-outputs.md).
    void ExpectRayEventSchema(const json& e, const std::string& where) {
        SCOPED_TRACE(where);
        ASSERT_TRUE(e.is_object());
        ASSERT_TRUE(e.contains("frame") && e["frame"].is_number_integer());
        EXPECT_GE(e["frame"].get<int>(), 1);
        ASSERT_TRUE(e.contains("source") && e["source"].is_string());
        const std::string source = e["source"];
        EXPECT_TRUE(source == "mouse" || source == "sight") << source;
        EXPECT_TRUE(IsVec(e["origin"], 3));
        ASSERT_TRUE(IsVec(e["direction"], 3));
        const float dx = e["direction"][0], dy = e["direction"][1], dz = e["direction"][2];
        EXPECT_NEAR(std::sqrt(dx * dx + dy * dy + dz * dz), 1.0f, 1e-5f);  // unit length
        ASSERT_TRUE(e.contains("settings") && e["settings"].is_object());
        EXPECT_TRUE(e["settings"]["maxDistance"].is_number());
        EXPECT_TRUE(e["settings"]["layerMask"].is_number_unsigned());
        EXPECT_TRUE(e["settings"]["hitFromInside"].is_boolean());
        ASSERT_TRUE(e.contains("mousePixel"));
        if (source == "mouse") {
            EXPECT_TRUE(IsVec(e["mousePixel"], 2));
        } else {
            EXPECT_TRUE(e["mousePixel"].is_null());
        }
        ASSERT_TRUE(e.contains("hit"));
        if (!e["hit"].is_null()) {
            const json& h = e["hit"];
            EXPECT_TRUE(h["object"].is_string());
            EXPECT_TRUE(h["id"].is_number_integer());
            EXPECT_TRUE(h["layer"].is_number_integer());
            EXPECT_TRUE(h["distance"].is_number());
            EXPECT_GE(h["distance"].get<float>(), 0.0f);
            EXPECT_TRUE(IsVec(h["point"], 3));
            EXPECT_TRUE(IsVec(h["normal"], 3));
        }
    }

    // The "rays N" of the summary line.
    long SummaryRays(const std::string& out) {
        std::smatch m;
        static const std::regex summary("frames [0-9]+, rays ([0-9]+),");
        return std::regex_search(out, m, summary) ? std::stol(m[1]) : -1;
    }

    bool IsEmptyOrMissing(const fs::path& dir) {
        std::error_code ec;
        return !fs::exists(dir, ec) || fs::is_empty(dir, ec);
    }

    // Sets an environment variable for one scope and puts the old value back.
    class ScopedEnv {
    public:
        ScopedEnv(const char* name, const char* value) : name(name) {
            if (const char* old = std::getenv(name)) {
                had = true;
                previous = old;
            }
            ::setenv(name, value, 1);
        }
        ~ScopedEnv() {
            if (had) {
                ::setenv(name, previous.c_str(), 1);
            } else {
                ::unsetenv(name);
            }
        }
        ScopedEnv(const ScopedEnv&) = delete;
        ScopedEnv& operator=(const ScopedEnv&) = delete;

    private:
        const char* name;
        std::string previous;
        bool had = false;
    };
}

using DemoRunTests::ReadLines;

TEST(DemoRun, DefaultDemo_Succeeds_WritesEveryPictureAndOneLogLinePerRay) {
    // Assets/Scripts/demo.txt, as a user runs it: exit 0, each screenshot/pickmap it names, and
    // events.jsonl with one well-formed line per ray: one mouse ray per click of the script, at
    // its pixel and in its order, and one sight ray per K tap.
    NCL_DEMO_BACKEND_OR_SKIP(backend);
    DemoOptions options;
    options.outDir = DemoSupport::FreshOutDir("default").string();
    options.gl = backend;
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    ASSERT_EQ(r.code, ExitStatus(ExitCode::Success)) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;

    const fs::path defaultScript = fs::path(NCL_ASSET_DIR) / "Scripts" / "demo.txt";
    ScriptParseResult parsed = LoadScript(defaultScript.string());
    ASSERT_TRUE(parsed.Ok()) << parsed.ErrorText();
    int pictures = 0;
    for (const ScriptCommand& c : parsed.script.commands) {
        const auto* shot = std::get_if<Commands::Screenshot>(&c);
        const auto* pick = std::get_if<Commands::Pickmap>(&c);
        if (shot || pick) {
            ++pictures;
            const fs::path file = fs::path(options.outDir) / (shot ? shot->file : pick->file);
            EXPECT_TRUE(fs::is_regular_file(file)) << file;
            EXPECT_NE(r.out.find("wrote " + file.string()), std::string::npos) << "not reported: " << file;
            std::error_code ec;
            EXPECT_GT(fs::file_size(file, ec), 1000u) << file;
        }
    }
    EXPECT_GE(pictures, 8);

    const std::vector<std::string> lines = ReadLines(fs::path(options.outDir) / "events.jsonl");
    const long rays = DemoRunTests::SummaryRays(r.out);
    EXPECT_EQ(static_cast<long>(lines.size()), rays) << r.out;
    // demo.txt taps Q before its first click and toggles it twice (off, on) around the camera
    // flight with no click between, so every click is a left click in select mode; its one K tap
    // comes with a selection. Hence: mouse rays = clicks, sight rays = K taps.
    std::vector<Vector2> clicks;
    long kTaps = 0;
    for (const ScriptCommand& c : parsed.script.commands) {
        if (const auto* click = std::get_if<Commands::Click>(&c)) {
            ASSERT_EQ(click->button, MouseButtons::LEFT);
            ASSERT_TRUE(click->pixel.has_value());
            clicks.push_back(*click->pixel);
        }
        const auto* tap = std::get_if<Commands::Tap>(&c);
        kTaps += tap && tap->key == KeyboardKeys::K;
    }
    std::vector<Vector2> mousePixels;
    long sightRays = 0;
    for (const std::string& line : lines) {
        const json e = json::parse(line, nullptr, false);
        if (e.value("source", "") == "mouse" && e["mousePixel"].is_array()) {
            mousePixels.emplace_back(e["mousePixel"][0].get<float>(), e["mousePixel"][1].get<float>());
        }
        sightRays += e.value("source", "") == "sight";
    }
    EXPECT_EQ(mousePixels, clicks);
    EXPECT_EQ(sightRays, kTaps);
    std::set<std::string> sources;
    int previousFrame = 0;
    for (size_t i = 0; i < lines.size(); ++i) {
        const json e = json::parse(lines[i], nullptr, false);
        ASSERT_FALSE(e.is_discarded()) << "line " << i + 1 << " is not JSON: " << lines[i];
        DemoRunTests::ExpectRayEventSchema(e, "events.jsonl line " + std::to_string(i + 1));
        sources.insert(e.value("source", ""));
        EXPECT_GE(e.value("frame", 0), previousFrame);  // in frame order
        previousFrame = e.value("frame", 0);
    }
    EXPECT_EQ(sources, (std::set<std::string>{"mouse", "sight"}));
}

TEST(DemoRun, OneRayPerClick_EventLogHasOneLinePerClick) {
    // tests/Scripts/one-ray-per-click.txt: click, wait 30, click, wait 10 -> exactly 2 lines.
    NCL_DEMO_BACKEND_OR_SKIP(backend);
    DemoOptions options;
    options.script = DemoSupport::Script("one-ray-per-click.txt").string();
    options.outDir = DemoSupport::FreshOutDir("one-ray-per-click").string();
    options.gl = backend;
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    ASSERT_EQ(r.code, ExitStatus(ExitCode::Success)) << r.err;
    const std::vector<std::string> lines = ReadLines(fs::path(options.outDir) / "events.jsonl");
    ASSERT_EQ(lines.size(), 2u);
    for (const std::string& line : lines) {
        const json e = json::parse(line);
        EXPECT_EQ(e["source"], "mouse");
        EXPECT_EQ(e["mousePixel"], json::array({373.0, 231.0}));
        EXPECT_EQ(e["hit"]["object"], "cube-0-4");
    }
    EXPECT_LT(json::parse(lines[0])["frame"].get<int>(), json::parse(lines[1])["frame"].get<int>());
}

TEST(DemoRun, FailingExpect_ExitsExpectFailed_NamingFileLineColumn) {
    // errors/expect-fails.txt line 8 "expect selected sphere-0-0" while cube-0-4 is selected.
    NCL_DEMO_BACKEND_OR_SKIP(backend);
    DemoOptions options;
    options.script = DemoSupport::Script("errors/expect-fails.txt").string();
    options.outDir = DemoSupport::FreshOutDir("expect-fails").string();
    options.gl = backend;
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    EXPECT_EQ(r.code, ExitStatus(ExitCode::ExpectFailed));
    EXPECT_NE(r.err.find("expect-fails.txt:8:1: expectation failed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'cube-0-4'"), std::string::npos) << r.err;  // says what was found
    EXPECT_EQ(r.err.find(":6:1:"), std::string::npos) << "lines that held are not reported: " << r.err;
    EXPECT_NE(r.out.find("2 passed, 1 failed"), std::string::npos) << r.out;
}

TEST(DemoRun, BadScript_ExitsBadUsage_WritesNothing) {
    // errors/typo.txt: "clik" on line 6, after a screenshot line: the whole script is checked
    // first, so not even the output folder is made.
    DemoOptions options;
    options.script = DemoSupport::Script("errors/typo.txt").string();
    const fs::path out = DemoSupport::FreshOutDir("typo");
    options.outDir = out.string();
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    EXPECT_EQ(r.code, ExitStatus(ExitCode::BadUsage));
    EXPECT_NE(r.err.find("typo.txt:6:1: unknown command 'clik' (did you mean 'click'?)"), std::string::npos) << r.err;
    EXPECT_TRUE(DemoRunTests::IsEmptyOrMissing(out)) << out;
}

TEST(DemoRun, MissingScript_ExitsBadUsage_NamingThePath) {
    DemoOptions options;
    options.script = (fs::path(NCL_TEST_OUTPUT_DIR) / "demo-run" / "no-such-script.txt").string();
    const fs::path out = DemoSupport::FreshOutDir("missing-script");
    options.outDir = out.string();
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    EXPECT_EQ(r.code, ExitStatus(ExitCode::BadUsage));
    EXPECT_NE(r.err.find("no-such-script.txt: cannot read script"), std::string::npos) << r.err;
    EXPECT_TRUE(DemoRunTests::IsEmptyOrMissing(out));
}

TEST(DemoRun, OutputFolderUnderARegularFile_ExitsIOFailure) {
    //   demo-run/a-file (regular file) / out  <- cannot be created
    const fs::path base = DemoSupport::FreshOutDir("io-failure");
    fs::create_directories(base);
    const fs::path file = base / "a-file";
    std::ofstream(file) << "not a folder\n";
    DemoOptions options;
    options.script = DemoSupport::Script("layers.txt").string();
    options.outDir = (file / "out").string();
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    EXPECT_EQ(r.code, ExitStatus(ExitCode::IOFailure));
    EXPECT_NE(r.err.find(options.outDir), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cannot create output folder"), std::string::npos) << r.err;
}

TEST(DemoRun, GLBackendThatCannotStart_ExitsBadEnvironment_WritesNoLog) {
    // --gl auto with NCL_GL=nope (the environment override): no context, exit 3, and the output
    // folder holds no events.jsonl or pictures.
    DemoRunTests::ScopedEnv env("NCL_GL", "nope");
    DemoOptions options;
    options.script = DemoSupport::Script("layers.txt").string();
    const fs::path out = DemoSupport::FreshOutDir("bad-gl");
    options.outDir = out.string();
    options.gl = "auto";
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    EXPECT_EQ(r.code, ExitStatus(ExitCode::BadEnvironment));
    EXPECT_NE(r.err.find("NCL_GL='nope'"), std::string::npos) << r.err;
    EXPECT_TRUE(DemoRunTests::IsEmptyOrMissing(out));
}

TEST(DemoRun, DumpScene_WritesTheCameraAndEveryObject) {
    // layers.txt ends with the camera it set (28, 10, 51.5), pitch 0, yaw 0, at 640x360.
    NCL_DEMO_BACKEND_OR_SKIP(backend);
    DemoOptions options;
    options.script = DemoSupport::Script("layers.txt").string();
    const fs::path out = DemoSupport::FreshOutDir("dump-scene");
    options.outDir = out.string();
    options.dumpScene = (out / "scene.json").string();
    options.gl = backend;
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    ASSERT_EQ(r.code, ExitStatus(ExitCode::Success)) << r.err;
    std::ifstream in(options.dumpScene);
    const json scene = json::parse(in, nullptr, false);
    ASSERT_FALSE(scene.is_discarded()) << options.dumpScene << " is not JSON";

    const json& cam = scene["camera"];
    EXPECT_EQ(cam["position"], json::array({28.0, 10.0, 51.5}));
    EXPECT_EQ(cam["pitch"], 0.0);
    EXPECT_EQ(cam["yaw"], 0.0);
    EXPECT_EQ(cam["fov"], 45.0);
    EXPECT_NEAR(cam["near"].get<double>(), 0.1, 1e-6);
    EXPECT_EQ(cam["far"], 500.0);
    EXPECT_EQ(cam["viewport"], json::array({640.0, 360.0}));

    TutorialGame reference;
    const auto& objects = reference.GetWorld().GetObjects();
    ASSERT_TRUE(scene["objects"].is_array());
    ASSERT_EQ(scene["objects"].size(), objects.size());
    for (size_t i = 0; i < objects.size(); ++i) {
        const json& o = scene["objects"][i];
        const GameObject& ref = *objects[i];
        SCOPED_TRACE(ref.GetName());
        EXPECT_EQ(o["name"], ref.GetName());
        EXPECT_TRUE(o["id"].is_number_integer());
        EXPECT_EQ(o["layer"], ref.GetLayer());
        EXPECT_EQ(o["active"], true);
        ASSERT_TRUE(o["volume"].is_object());
        EXPECT_EQ(o["volume"]["type"], VolumeTypeName(ref.GetBoundingVolume()->type));
        const Vector3& p = ref.GetTransform().GetPosition();
        EXPECT_EQ(o["position"], json::array({p.x, p.y, p.z}));
        EXPECT_TRUE(DemoRunTests::IsVec(o["orientation"], 4));
        EXPECT_TRUE(DemoRunTests::IsVec(o["scale"], 3));
    }
    EXPECT_NE(r.out.find("wrote " + options.dumpScene), std::string::npos);
}

TEST(DemoRun, MissingAssetFolder_WithAScript_ExitsBadEnvironment_NamingThePath) {
    // --assets <a folder that does not exist> with a script of our own.
    DemoOptions options;
    options.script = DemoSupport::Script("layers.txt").string();
    const fs::path out = DemoSupport::FreshOutDir("missing-assets");
    options.outDir = out.string();
    options.assets = (fs::path(NCL_TEST_OUTPUT_DIR) / "demo-run" / "no-such-assets").string();
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    EXPECT_EQ(r.code, ExitStatus(ExitCode::BadEnvironment)) << r.err;
    EXPECT_NE(r.err.find(options.assets), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "events.jsonl"));
}

TEST(DemoRun, MissingAssetFolder_DefaultScript_ExitsBadEnvironment_NamingThePath) {
    // --assets <missing> and no script: the default script lives in that folder, but what is
    // wrong is the environment (the asset folder), not the user's script.
    DemoOptions options;
    const fs::path out = DemoSupport::FreshOutDir("missing-assets-default");
    options.outDir = out.string();
    options.assets = (fs::path(NCL_TEST_OUTPUT_DIR) / "demo-run" / "no-such-assets").string();
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    EXPECT_EQ(r.code, ExitStatus(ExitCode::BadEnvironment)) << r.err;
    EXPECT_NE(r.err.find(options.assets), std::string::npos) << r.err;
    EXPECT_TRUE(DemoRunTests::IsEmptyOrMissing(out));
}

TEST(DemoOptions, UnknownGlName_IsBadUsage) {
    // --gl nope: refused by the command line, before anything runs.
    std::vector<std::string> args = {"csc8503-demo", "--gl", "nope"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    DemoOptions options;
    testing::internal::CaptureStderr();
    testing::internal::CaptureStdout();
    const std::optional<ExitCode> code = ParseDemoOptions(static_cast<int>(argv.size()), argv.data(), options);
    testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, ExitCode::BadUsage);
    EXPECT_NE(err.find("nope"), std::string::npos) << err;
}

TEST(DemoOptions, SizeAndOut_AreRead) {
    std::vector<std::string> args = {"csc8503-demo", "s.txt", "--out", "dir", "--size", "640x360"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    DemoOptions options;
    EXPECT_EQ(ParseDemoOptions(static_cast<int>(argv.size()), argv.data(), options), std::nullopt);
    EXPECT_EQ(options.script, "s.txt");
    EXPECT_EQ(options.outDir, "dir");
    EXPECT_EQ(options.width, 640);
    EXPECT_EQ(options.height, 360);
    EXPECT_TRUE(options.sizeGiven);
}
