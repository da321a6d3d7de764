// The golden comparison itself: the driver picks the tolerance, and a changed picture fails.
//   golden (default_scene.png)  vs  the same pixels with a block repainted
#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>

#include "GoldenCompare.h"

namespace GoldenCompareTests {
    using NCL::Rendering::Image;

    Image LoadGolden(const std::string& name) {
        Image image;
        const NCL::Rendering::Status s =
            NCL::Rendering::ReadImage(std::filesystem::path(NCL_GOLDEN_DIR) / (name + ".png"), image);
        EXPECT_TRUE(s.IsOk()) << s.Message();
        return image;
    }

    // Repaints a w x h block at (x, y) in magenta: a changed object, not rasterisation noise.
    void Repaint(Image& image, int x0, int y0, int w, int h) {
        for (int y = y0; y < y0 + h; ++y) {
            for (int x = x0; x < x0 + w; ++x) {
                std::uint8_t* p = image.Pixel(x, y);
                p[0] = 255, p[1] = 0, p[2] = 255, p[3] = 255;
            }
        }
    }

    TEST(GoldenCompare, DriverPicksTheTolerance) {
        EXPECT_EQ(GoldenCompare::ToleranceFor("llvmpipe (LLVM 15.0.6, 256 bits)").channelTolerance, 2);
        EXPECT_EQ(GoldenCompare::ToleranceFor("NVIDIA H200/PCIe/SSE2").channelTolerance, 32);
        EXPECT_EQ(GoldenCompare::ToleranceFor("softpipe").window, 6);
        EXPECT_EQ(GoldenCompare::ToleranceFor("llvmpipe (LLVM 15.0.6, 256 bits)").window, 0);
    }

    TEST(GoldenCompare, SamePixels_PassOnEveryDriver) {
        const Image golden = LoadGolden("default_scene");
        ASSERT_GT(golden.width, 0);
        GoldenCompare::ExpectMatchesGolden("llvmpipe", golden, "default_scene");
        GoldenCompare::ExpectMatchesGolden("NVIDIA H200/PCIe/SSE2", golden, "default_scene");
    }

    TEST(GoldenCompare, RepaintedBlock_FailsOnEveryDriver) {
        // 100 x 60 px of 640 x 360 (2.6%): beyond both tolerances.
        if (GoldenCompare::UpdateRequested()) {
            GTEST_SKIP() << "NCL_UPDATE_GOLDENS=1 rewrites goldens instead of comparing";
        }
        Image changed = LoadGolden("default_scene");
        ASSERT_GT(changed.width, 160);
        Repaint(changed, 300, 150, 100, 60);
        EXPECT_NONFATAL_FAILURE(GoldenCompare::ExpectMatchesGolden("llvmpipe", changed, "default_scene"),
                                "pixels differ");
        EXPECT_NONFATAL_FAILURE(GoldenCompare::ExpectMatchesGolden("NVIDIA H200/PCIe/SSE2", changed, "default_scene"),
                                "pixels differ");
    }

    TEST(GoldenCompare, CursorSizedBlock_FailsPerRegion) {
        // 8 x 12 px (96 pixels, 0.04% of 640 x 360, less than the cursor's 132) in magenta: the
        // old global 2% let it through on other drivers; per region a window inside the block
        // differs by the block's own colour difference from the grey floor at (40, 300), far
        // over 62. (llvmpipe's per-pixel 0.05%, 115 pixels, lets it through too: there the hash,
        // and the region checks of GoldenRegions.h, guard what each golden must show.)
        if (GoldenCompare::UpdateRequested()) {
            GTEST_SKIP() << "NCL_UPDATE_GOLDENS=1 rewrites goldens instead of comparing";
        }
        Image changed = LoadGolden("default_scene");
        ASSERT_GT(changed.width, 60);
        Repaint(changed, 40, 300, 8, 12);
        EXPECT_NONFATAL_FAILURE(GoldenCompare::ExpectMatchesGolden("softpipe", changed, "default_scene"),
                                "region differs");
    }

    TEST(GoldenCompare, FewSmallDifferences_PassOnlyWithinTheDriversAllowance) {
        // 200 scattered pixels (0.09% of 640 x 360) off by 10 in green: beyond llvmpipe's 0.05% of
        // pixels off by more than 2, within another driver's allowance (a 6 x 6 window holds at
        // most a few of them: its mean moves by about 10 / 36 per pixel).
        if (GoldenCompare::UpdateRequested()) {
            GTEST_SKIP() << "NCL_UPDATE_GOLDENS=1 rewrites goldens instead of comparing";
        }
        Image changed = LoadGolden("default_scene");
        for (int i = 0; i < 200; ++i) {
            std::uint8_t* p = changed.Pixel((i * 37) % changed.width, (i * 11) % changed.height);
            p[1] = static_cast<std::uint8_t>(p[1] > 127 ? p[1] - 10 : p[1] + 10);
        }
        EXPECT_NONFATAL_FAILURE(GoldenCompare::ExpectMatchesGolden("llvmpipe", changed, "default_scene"),
                                "pixels differ");
        GoldenCompare::ExpectMatchesGolden("NVIDIA H200/PCIe/SSE2", changed, "default_scene");
    }
}
