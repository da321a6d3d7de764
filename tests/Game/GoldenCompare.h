#pragma once
// Golden-image comparison, for the renderer's fixed scenes and the demo's pictures alike. Pass on
// an exact hash match of the decoded RGBA; otherwise by the tolerance of the driver that drew it:
//  - Mesa llvmpipe (the goldens' driver): at most 0.05% of pixels differ by more than 2 in any
//    channel;
//  - any other driver (a GPU): at most 2% of pixels differ by more than 32. Rasterisation rules,
//    MSAA sample positions and shadow-map filtering differ between drivers along edges and
//    shadow borders; a wrong colour, object, ray or text line changes far more than 2%.
// On failure actual, expected and diff PNGs are written under NCL_TEST_OUTPUT_DIR/golden-failures
// and their paths printed. NCL_UPDATE_GOLDENS=1 rewrites the golden instead of comparing; under
// CI=true it is refused (every golden comparison fails, naming the refusal).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "Image.h"
#include "ImageReader.h"
#include "PNGWriter.h"

namespace GoldenCompare {
    struct Tolerance {
        double maxDifferingFraction;
        int channelTolerance;
    };
    constexpr Tolerance SameDriver{0.0005, 2};   // llvmpipe, as the goldens were made
    constexpr Tolerance OtherDriver{0.02, 32};

    inline Tolerance ToleranceFor(const std::string& glRenderer) {
        return glRenderer.find("llvmpipe") != std::string::npos ? SameDriver : OtherDriver;
    }

    inline std::uint64_t Hash(const NCL::Rendering::Image& image) {  // FNV-1a 64 over size and pixels
        std::uint64_t h = 1469598103934665603ull;
        auto mix = [&](std::uint8_t b) { h = (h ^ b) * 1099511628211ull; };
        for (int shift = 0; shift < 32; shift += 8) {
            mix(static_cast<std::uint8_t>(image.width >> shift));
            mix(static_cast<std::uint8_t>(image.height >> shift));
        }
        for (std::uint8_t b : image.rgba) mix(b);
        return h;
    }

    inline bool UpdateAsked() {
        const char* v = std::getenv("NCL_UPDATE_GOLDENS");
        return v && std::string(v) == "1";
    }

    inline bool UnderCI() {
        const char* v = std::getenv("CI");
        return v && std::string(v) == "true";
    }

    // NCL_UPDATE_GOLDENS=1 rewrites goldens, except under CI=true (.ci/run): there it is refused,
    // as a rewrite would make every golden pass; ExpectMatchesGolden then fails and compares.
    inline bool UpdateRequested() { return UpdateAsked() && !UnderCI(); }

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
        const int ChannelTolerance = tolerance.channelTolerance;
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
        const bool sameSize = expected.width == actual.width && expected.height == actual.height;
        if (sameSize && Hash(expected) == Hash(actual)) {
            return;
        }
        int differing = 0;
        Image diff(actual.width, actual.height);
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
        if (sameSize && fraction <= tolerance.maxDifferingFraction) {
            return;
        }
        WriteOrReport(actualPath, actual);
        WriteOrReport(expectedPath, expected);
        if (sameSize) WriteOrReport(diffPath, diff);
        ADD_FAILURE() << name << ": "
                      << (sameSize ? std::to_string(differing) + " pixels differ by more than " +
                                         std::to_string(ChannelTolerance) + " (" + std::to_string(fraction * 100.0) +
                                         "%, allowed " + std::to_string(tolerance.maxDifferingFraction * 100.0) +
                                         "% on " + glRenderer + ")"
                                   : std::string("size differs"))
                      << "\n  actual:   " << actualPath.string() << "\n  expected: " << expectedPath.string()
                      << "\n  diff:     " << diffPath.string() << "\n  (NCL_UPDATE_GOLDENS=1 regenerates the goldens)";
    }
}
