// Golden images: fixed scenes at 640x360 compared on decoded RGBA with tests/golden/*.png.
// Pass on an exact hash match; otherwise when at most 0.05% of pixels differ by more than 2 in
// any channel (same driver: Mesa llvmpipe). On another driver the comparison is skipped. On
// failure actual, expected and diff PNGs are written under the build tree and their paths
// printed. NCL_UPDATE_GOLDENS=1 rewrites the goldens instead of comparing.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "GameRenderTestSupport.h"
#include "ImageReader.h"
#include "PNGWriter.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Rendering;

namespace GoldenImageTests {
    constexpr double MaxDifferingFraction = 0.0005;  // 0.05% of pixels
    constexpr int ChannelTolerance = 2;

    std::uint64_t Hash(const Image& image) {  // FNV-1a 64 over size and pixels
        std::uint64_t h = 1469598103934665603ull;
        auto mix = [&](std::uint8_t b) { h = (h ^ b) * 1099511628211ull; };
        for (int shift = 0; shift < 32; shift += 8) {
            mix(static_cast<std::uint8_t>(image.width >> shift));
            mix(static_cast<std::uint8_t>(image.height >> shift));
        }
        for (std::uint8_t b : image.rgba) mix(b);
        return h;
    }

    bool UpdateRequested() {
        const char* v = std::getenv("NCL_UPDATE_GOLDENS");
        return v && std::string(v) == "1";
    }

    void WriteOrReport(const std::filesystem::path& path, const Image& image) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        const Status s = WritePNG(path, image);
        if (!s) ADD_FAILURE() << s.Message();
    }

    // Compares `actual` with tests/golden/<name>.png (see the banner).
    void ExpectMatchesGolden(const HeadlessContext& ctx, const Image& actual, const std::string& name) {
        const std::filesystem::path golden = std::filesystem::path(NCL_GOLDEN_DIR) / (name + ".png");
        if (UpdateRequested()) {
            PNGOptions small;  // goldens are committed: compress hard
            small.filter = -1;
            small.zlibLevel = 9;
            small.zlibStrategy = 0;
            std::error_code ec;
            std::filesystem::create_directories(golden.parent_path(), ec);
            const Status s = WritePNG(golden, actual, small);
            ASSERT_TRUE(s.IsOk()) << s.Message();
            std::printf("updated %s\n", golden.c_str());
            return;
        }
        if (ctx.Info().renderer.find("llvmpipe") == std::string::npos) {
            GTEST_SKIP() << "goldens are made on llvmpipe; this driver is " << ctx.Info().renderer;
        }
        const std::filesystem::path failures = std::filesystem::path(NCL_TEST_OUTPUT_DIR) / "golden-failures";
        Image expected;
        if (Status s = ReadImage(golden, expected); !s) {
            WriteOrReport(failures / (name + ".actual.png"), actual);
            FAIL() << s.Message() << "\n(run with NCL_UPDATE_GOLDENS=1 to create it; actual frame: "
                   << (failures / (name + ".actual.png")).string() << ")";
        }
        if (expected.width == actual.width && expected.height == actual.height && Hash(expected) == Hash(actual)) {
            return;
        }
        int differing = 0;
        Image diff(actual.width, actual.height);
        const bool sameSize = expected.width == actual.width && expected.height == actual.height;
        if (sameSize) {
            for (int y = 0; y < actual.height; ++y) {
                for (int x = 0; x < actual.width; ++x) {
                    const std::uint8_t* a = actual.Pixel(x, y);
                    const std::uint8_t* e = expected.Pixel(x, y);
                    int worst = 0;
                    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(e[c])));
                    std::uint8_t* d = diff.Pixel(x, y);
                    const std::uint8_t grey = static_cast<std::uint8_t>((a[0] + a[1] + a[2]) / 12);
                    d[0] = worst > ChannelTolerance ? 255 : grey;
                    d[1] = worst > ChannelTolerance ? 0 : grey;
                    d[2] = worst > ChannelTolerance ? 255 : grey;
                    d[3] = 255;
                    differing += worst > ChannelTolerance;
                }
            }
        }
        const double fraction = sameSize ? static_cast<double>(differing) / (actual.width * actual.height) : 1.0;
        if (sameSize && fraction <= MaxDifferingFraction) {
            return;
        }
        const auto actualPath = failures / (name + ".actual.png");
        const auto expectedPath = failures / (name + ".expected.png");
        const auto diffPath = failures / (name + ".diff.png");
        WriteOrReport(actualPath, actual);
        WriteOrReport(expectedPath, expected);
        if (sameSize) WriteOrReport(diffPath, diff);
        ADD_FAILURE() << name << ": " << (sameSize ? std::to_string(differing) + " pixels differ by more than " +
                                                         std::to_string(ChannelTolerance) + " (" +
                                                         std::to_string(fraction * 100.0) + "%, allowed 0.05%)"
                                                   : std::string("size differs"))
                      << "\n  actual:   " << actualPath.string() << "\n  expected: " << expectedPath.string()
                      << "\n  diff:     " << diffPath.string()
                      << "\n  (NCL_UPDATE_GOLDENS=1 regenerates the goldens)";
    }

    Image Render(GameTechRenderer& renderer, const GameWorld& world, const RenderFrameOptions& frame) {
        Image image;
        Status s = renderer.Render(world, frame);
        if (s) s = renderer.ReadPixels(image);
        EXPECT_TRUE(s.IsOk()) << s.Message();
        return image;
    }

    RenderFrameOptions SceneOnly() {
        RenderFrameOptions f;
        f.debugLines = false;
        f.debugText = false;
        return f;
    }
}

TEST(GoldenImage, DefaultScene) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    Debug::Clear();
    TutorialGame game;
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), GoldenImageTests::SceneOnly()),
                                          "default_scene");
}

TEST(GoldenImage, SelectedObject) {
    // A left click on a cube in the front row: it turns green.
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    Debug::Clear();
    TutorialGame game;
    GameRenderTestSupport::Click(game, Vector2(406, 244));
    ASSERT_NE(game.GetSelectedObject(), nullptr);
    EXPECT_EQ(game.GetSelectedObject()->GetColour(), TutorialGame::SelectedColour);
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), GoldenImageTests::SceneOnly()),
                                          "selected_object");
    Debug::Clear();
}

TEST(GoldenImage, DebugRay) {
    // A yellow ray across the grid, a magenta one ending in a cube, and an axis cross.
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    Debug::Clear();
    TutorialGame game;
    Debug::DrawLine(Vector3(-20, 12, 40), Vector3(35, 10, -5), Debug::YELLOW, 3.0f);
    Debug::DrawLine(Vector3(-10, 10, 10), Vector3(0, 10, 0), Debug::MAGENTA);
    Debug::DrawAxisLines(Matrix4::Translation(Vector3(-8, 4, 30)), 6.0f);
    RenderFrameOptions f;
    f.debugText = false;
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), f), "debug_ray");
    Debug::Clear();
}

TEST(GoldenImage, Text) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    Debug::Clear();
    TutorialGame game;
    Debug::Print("Selected: cube-0-6 (61.70)", Vector2(5, 5), Vector4(0.2f, 1.0f, 0.2f, 1.0f));
    Debug::Print("Sees: sphere-3-4", Vector2(5, 10), Debug::MAGENTA);
    Debug::Print("Press Q to change to select mode!", Vector2(5, 85), Debug::WHITE);
    Debug::Print("Mouse ray layers (M): all", Vector2(5, 90), Debug::YELLOW);
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), {}), "text");
    Debug::Clear();
}

TEST(GoldenImage, Cursor) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    Debug::Clear();
    TutorialGame game;
    RenderFrameOptions f = GoldenImageTests::SceneOnly();
    f.cursor = Vector2(320, 180);
    GoldenImageTests::ExpectMatchesGolden(*ctx, GoldenImageTests::Render(*renderer, game.GetWorld(), f), "cursor");
}

TEST(GoldenImage, SameSceneTwice_ByteIdentical) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    Debug::Clear();
    TutorialGame game;
    Debug::DrawLine(Vector3(-20, 12, 40), Vector3(35, 10, -5), Debug::YELLOW);
    Debug::Print("determinism", Vector2(5, 5));
    RenderFrameOptions f;
    f.cursor = Vector2(100, 100);
    const Image a = GoldenImageTests::Render(*renderer, game.GetWorld(), f);
    const Image b = GoldenImageTests::Render(*renderer, game.GetWorld(), f);
    EXPECT_TRUE(a.rgba == b.rgba);
    Debug::Clear();
}
