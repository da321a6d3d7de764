// Scene size limits: a million objects load (and quickly: converted as they are parsed, no JSON
// tree of the whole file), ten million are refused at SceneLimits::MaxObjects + 1 with the limit
// named, without parsing the rest.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

#include "SceneFile.h"
#include "TutorialGame.h"

namespace SceneLimitTests {
    using namespace NCL::CSC8503;

    // {"objects": [{"name": "o0", ...}, ...]}: `count` spheres in a grid, compact JSON.
    std::string ManySpheres(std::size_t count) {
        std::string text = "{\"objects\": [";
        text.reserve(count * 80 + 32);
        char buf[128];
        for (std::size_t i = 0; i < count; ++i) {
            std::snprintf(buf, sizeof buf, "%s{\"name\":\"o%zu\",\"volume\":{\"type\":\"Sphere\",\"radius\":0.5},\"position\":[%zu,0,%zu]}",
                          i ? "," : "", i, i % 1000, i / 1000);
            text += buf;
        }
        return text + "]}";
    }

    // {"objects": [{"name": "o0"}, ...]}: the smallest objects a scene may hold (about 16 bytes each).
    std::string ManyNames(std::size_t count) {
        std::string text = "{\"objects\": [";
        text.reserve(count * 20 + 32);
        char buf[48];
        for (std::size_t i = 0; i < count; ++i) {
            std::snprintf(buf, sizeof buf, "%s{\"name\":\"o%zu\"}", i ? "," : "", i);
            text += buf;
        }
        return text + "]}";
    }

    double Seconds(std::chrono::steady_clock::time_point since) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    }

    TEST(SceneLimits, OneMillionObjects_Load) {
        const std::string text = ManySpheres(1'000'000);
        const auto start = std::chrono::steady_clock::now();
        const std::clock_t cpuStart = std::clock();
        const SceneLoadResult r = ParseScene(text, "million.json", ".");
        const double parse = Seconds(start);
        const double parseCpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        ASSERT_TRUE(r.Ok()) << r.error;
        ASSERT_EQ(r.scene.objects.size(), 1'000'000u);
        EXPECT_EQ(r.scene.objects.back().name, "o999999");
        EXPECT_EQ(r.scene.objects.back().position.z, 999.0f);
        const auto built = std::chrono::steady_clock::now();
        const std::clock_t cpuBuilt = std::clock();
        TutorialGame game(std::make_shared<const SceneDescription>(r.scene));
        EXPECT_EQ(game.GetWorld().GetObjects().size(), 1'000'000u);
        const double build = Seconds(built);
        const double buildCpu = static_cast<double>(std::clock() - cpuBuilt) / CLOCKS_PER_SEC;
        std::printf("1M objects (%zu MB of JSON): parsed in %.2f s (%.2f s of CPU), world built in %.2f s (%.2f s of CPU)\n",
                    text.size() >> 20, parse, parseCpu, build, buildCpu);
        // Allowed, and the time printed; how fast is a figure for the note and the README (about
        // 7.4 s of CPU to parse and 2 s to build, measured at a load average of 13 on 2 cores),
        // not an assertion: speed is checked by benchmarks that print figures, never by a timed
        // test (and this one runs under the sanitizers too).
    }

    // 3000 objects: the stop check is asked after objects 1024 and 2048; saying stop at the
    // second ends the load there, with no scene; never saying stop loads all 3000.
    TEST(SceneLimits, StopCheck_AskedEvery1024Objects) {
        const std::string text = ManyNames(3000);
        int asked = 0;
        const SceneLoadResult stopped = ParseScene(text, "s.json", ".", [&] { return ++asked == 2; });
        EXPECT_TRUE(stopped.stopped);
        EXPECT_EQ(asked, 2);
        EXPECT_EQ(stopped.error, "s.json: /objects/2048: loading stopped, as asked");
        EXPECT_TRUE(stopped.scene.objects.empty());
        asked = 0;
        const SceneLoadResult whole = ParseScene(text, "s.json", ".", [&] { return ++asked > 2; });
        ASSERT_TRUE(whole.Ok()) << whole.error;
        EXPECT_FALSE(whole.stopped);
        EXPECT_EQ(asked, 2);
        EXPECT_EQ(whole.scene.objects.size(), 3000u);
    }

    TEST(SceneLimits, TenMillionObjects_Refused) {
        const std::string text = ManyNames(10'000'000);
        const auto start = std::chrono::steady_clock::now();
        const SceneLoadResult r = ParseScene(text, "ten-million.json", ".");
        std::printf("10M objects (%zu MB): refused in %.2f s\n", text.size() >> 20, Seconds(start));
        EXPECT_EQ(r.error, "ten-million.json: /objects/2000000: more than 2000000 objects; a scene may hold at most 2000000");
        EXPECT_TRUE(r.scene.objects.empty());
    }
}
