#pragma once
// Golden-image comparison in GoogleTest (the comparison itself: Plugins/FileIO/ImageCompare.h,
// which the demo's `expect image` uses too), for the renderer's fixed scenes and the demo's pictures alike. Pass on
// an exact hash match of the decoded RGBA; otherwise by the tolerance of the driver that drew it:
//  - Mesa llvmpipe (the goldens' driver): at most 0.05% of pixels differ by more than 2 in any
//    channel;
//  - any other driver (softpipe, a GPU): per region. Every 6 x 6 pixel window, at every position,
//    has its mean R, G and B within 62 (of 255) of the golden's. A global count cannot tell a
//    driver from a missing picture element: the selected object, the debug ray and the cursor
//    change only 0.105%, 0.25% and 0.057% of the pixels of the plain scene (242, 576 and 132 of
//    640 x 360), far less than another driver does (softpipe has no MSAA: 5% of the pixels of
//    demo-sight.png differ by more than 32, 40% of some 32 x 32 tiles, along every edge and
//    glyph), so the old "2% of pixels by more than 32" passed a picture without them. A window's
//    mean averages edge noise away and keeps a small solid change. Measured at 640 x 360:
//    softpipe's worst window against the llvmpipe goldens is 50.3 (demo-side, in the help text;
//    text 46.7, demo-sight 42.0, cursor 24.4, debug_ray 19.1, default_scene 13.8); the smallest
//    golden-vs-golden one is 77.4 (cursor vs default_scene; the debug ray 125, the selected cube
//    205). 62 leaves 1.23x above softpipe and 1.25x below the cursor (GoldenPairTests holds every
//    pair to 1.2x).
// What a picture must show is checked apart, by region, on every driver (GoldenRegions.h).
// On failure actual, expected and diff PNGs are written under NCL_TEST_OUTPUT_DIR/golden-failures
// and their paths printed. NCL_UPDATE_GOLDENS=1 rewrites the golden instead of comparing; under
// CI=true it is refused (every golden comparison fails, naming the refusal).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "Image.h"
#include "ImageCompare.h"
#include "ImageReader.h"
#include "PNGWriter.h"

namespace GoldenCompare {
    inline void WriteOrReport(const std::filesystem::path& path, const NCL::Rendering::Image& image) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        const NCL::Rendering::Status s = NCL::Rendering::WritePNG(path, image);
        if (!s) ADD_FAILURE() << s.Message();
    }

    // Compares `actual` with tests/golden/<name>.png. `glRenderer` is the GL_RENDERER string of
    // the context that drew it, which picks the tolerance.
    inline void ExpectMatchesGolden(const std::string& glRenderer, const NCL::Rendering::Image& actual,
                                    const std::string& name) {
        using namespace NCL::Rendering;
        const std::filesystem::path golden = std::filesystem::path(NCL_GOLDEN_DIR) / (name + ".png");
        if (UpdateAsked() && UnderCI()) {
            ADD_FAILURE() << "NCL_UPDATE_GOLDENS=1 is refused under CI=true: CI compares goldens and never "
                             "rewrites them; "
                          << golden.string() << " was compared instead";
        }
        if (UpdateRequested()) {
            PNGOptions small;  // goldens are committed: compress hard
            small.filter = -1;
            small.zlibLevel = 9;
            small.zlibStrategy = 0;
            const Status s = WritePNG(golden, actual, small);
            ASSERT_TRUE(s.IsOk()) << s.Message();
            std::printf("updated %s\n", golden.c_str());
            return;
        }
        const Tolerance tolerance = ToleranceFor(glRenderer);
        const std::filesystem::path failures = std::filesystem::path(NCL_TEST_OUTPUT_DIR) / "golden-failures";
        const auto actualPath = failures / (name + ".actual.png");
        const auto expectedPath = failures / (name + ".expected.png");
        const auto diffPath = failures / (name + ".diff.png");
        Image expected;
        if (Status s = ReadImage(golden, expected); !s) {
            WriteOrReport(actualPath, actual);
            FAIL() << s.Message() << "\n(run with NCL_UPDATE_GOLDENS=1 to create it; actual frame: "
                   << actualPath.string() << ")";
        }
        const Comparison c = Compare(actual, expected, tolerance);
        if (c.passed) {
            return;
        }
        WriteOrReport(actualPath, actual);
        WriteOrReport(expectedPath, expected);
        if (c.sameSize) WriteOrReport(diffPath, c.diff);
        ADD_FAILURE() << name << ": " << c.summary << " on " << glRenderer
                      << "\n  actual:   " << actualPath.string() << "\n  expected: " << expectedPath.string()
                      << "\n  diff:     " << diffPath.string() << "\n  (NCL_UPDATE_GOLDENS=1 regenerates the goldens)";
    }
}
