// Every golden against every other golden fails, under both tolerances of GoldenCompare.h: the
// goldens' own driver's (llvmpipe, per pixel) and any other driver's (softpipe, per region), so
// that no picture element a golden exists for (selection, ray, cursor, text) can go missing and
// pass. The smallest pair, cursor vs default_scene (the arrow alone, 132 pixels), must still
// fail by a margin: at least 1.2x the per-region allowance (77.4 of 62), and 1.4x the per-pixel
// one (0.072% of 0.05%).
//   tests/golden/A.png as the actual picture  vs  tests/golden/B.png as the golden, A != B
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "GoldenCompare.h"
#include "ImageReader.h"

namespace GoldenPairTests {
    using NCL::Rendering::Image;

    struct Golden {
        std::string name;
        Image image;
    };

    std::vector<Golden> AllGoldens() {
        std::vector<Golden> all;
        for (const auto& entry : std::filesystem::directory_iterator(NCL_GOLDEN_DIR)) {
            if (entry.path().extension() != ".png") continue;
            Golden g{entry.path().stem().string(), {}};
            const NCL::Rendering::Status s = NCL::Rendering::ReadImage(entry.path(), g.image);
            EXPECT_TRUE(s.IsOk()) << s.Message();
            all.push_back(std::move(g));
        }
        std::sort(all.begin(), all.end(), [](const Golden& a, const Golden& b) { return a.name < b.name; });
        return all;
    }

    // One table per tolerance: row = actual, column = golden; each cell the measure the
    // tolerance judges by (% of pixels off, or the worst window's mean difference), "x" = fails.
    void ExpectEveryPairFails(const char* driver, double margin) {
        const std::vector<Golden> goldens = AllGoldens();
        ASSERT_GE(goldens.size(), 7u) << "tests/golden/ should hold at least the 7 goldens of GoldenImage and DemoGolden";
        const GoldenCompare::Tolerance tolerance = GoldenCompare::ToleranceFor(driver);
        const bool perRegion = tolerance.window > 0;
        std::printf("%s (%s): actual (row) vs golden (column)\n%-16s", driver,
                    perRegion ? "worst 6x6 window's mean difference, allowed 62" : "% of pixels off by more than 2, allowed 0.05",
                    "");
        for (const Golden& g : goldens) std::printf(" %15.15s", g.name.c_str());
        std::printf("\n");
        for (const Golden& a : goldens) {
            std::printf("%-16.16s", a.name.c_str());
            for (const Golden& b : goldens) {
                if (&a == &b) {
                    std::printf(" %15s", "-");
                    continue;
                }
                const GoldenCompare::Comparison c = GoldenCompare::Compare(a.image, b.image, tolerance);
                EXPECT_FALSE(c.passed) << a.name << " passes as " << b.name << " on " << driver;
                if (!c.sameSize) {
                    std::printf(" %15s", "size x");
                    continue;
                }
                const double measure = perRegion ? c.region.meanDifference : c.fraction * 100.0;
                const double allowed = perRegion ? tolerance.regionMeanTolerance : tolerance.maxDifferingFraction * 100.0;
                EXPECT_GE(measure, margin * allowed)
                    << a.name << " vs " << b.name << " on " << driver << ": fails by less than the margin";
                std::printf(" %13.3f %s", measure, c.passed ? "ok" : "x");
            }
            std::printf("\n");
        }
    }
}

TEST(GoldenPairs, EveryGoldenFailsAsEveryOther_Llvmpipe) {
    GoldenPairTests::ExpectEveryPairFails("llvmpipe (LLVM 15.0.6, 256 bits)", 1.4);
}

TEST(GoldenPairs, EveryGoldenFailsAsEveryOther_OtherDrivers) {
    GoldenPairTests::ExpectEveryPairFails("softpipe", 1.2);
}
