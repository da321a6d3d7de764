#pragma once
// Golden-image comparison, for the renderer's golden tests and the demo's `expect image`: an exact
// hash of the decoded RGBA, else the drawing driver's tolerance: on llvmpipe (the goldens' driver)
// at most 0.05% of pixels off by more than 2; elsewhere every 6 x 6 window's mean R, G, B within
// 62 of the golden's (why 62: docs/rendering.md). NCL_UPDATE_GOLDENS=1 rewrites; not under CI=true.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "Image.h"
#include "PNGWriter.h"

namespace GoldenCompare {
    // Per pixel (llvmpipe): at most maxDifferingFraction of the pixels differ by more than
    // channelTolerance. Per region (other drivers): every window x window mean within
    // regionMeanTolerance; the per-pixel figures then only colour the diff image.
    struct Tolerance {
        double maxDifferingFraction;
        int channelTolerance;
        int window = 0;  // 0: per pixel
        double regionMeanTolerance = 0.0;
    };
    constexpr Tolerance SameDriver{0.0005, 2};         // llvmpipe, as the goldens were made
    constexpr Tolerance OtherDriver{1.0, 32, 6, 62.0};  // see the banner for the measurements

    inline Tolerance ToleranceFor(const std::string& glRenderer) {
        return glRenderer.find("llvmpipe") != std::string::npos ? SameDriver : OtherDriver;
    }

    struct WorstRegion {
        double meanDifference = 0.0;  // the largest |mean| channel difference of any window
        int x = 0, y = 0;             // its top-left corner
    };

    // Every window x window box of a and b (same size) at every position, through summed-area
    // tables of R, G and B: the box whose mean differs most in one channel.
    inline WorstRegion WorstWindow(const NCL::Rendering::Image& a, const NCL::Rendering::Image& b, int window) {
        const int w = a.width, h = a.height, stride = w + 1;
        WorstRegion worst;
        if (w < window || h < window) return worst;
        std::vector<std::int64_t> sums(static_cast<size_t>(stride) * (h + 1) * 3, 0);  // (a - b) summed
        auto at = [&](int x, int y, int c) -> std::int64_t& { return sums[(static_cast<size_t>(y) * stride + x) * 3 + c]; };
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                for (int c = 0; c < 3; ++c) {
                    at(x + 1, y + 1, c) = int(a.Pixel(x, y)[c]) - int(b.Pixel(x, y)[c]) + at(x, y + 1, c) +
                                          at(x + 1, y, c) - at(x, y, c);
                }
            }
        }
        const double area = double(window) * window;
        for (int y = 0; y + window <= h; ++y) {
            for (int x = 0; x + window <= w; ++x) {
                for (int c = 0; c < 3; ++c) {
                    const std::int64_t s =
                        at(x + window, y + window, c) - at(x, y + window, c) - at(x + window, y, c) + at(x, y, c);
                    const double mean = std::abs(double(s)) / area;
                    if (mean > worst.meanDifference) worst = {mean, x, y};
                }
            }
        }
        return worst;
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

    struct Comparison {
        bool passed = false;
        bool sameSize = false;
        bool identical = false;      // the hashes matched
        int differing = 0;           // pixels with a channel off by more than channelTolerance
        double fraction = 1.0;       // differing / pixels (1 when the sizes differ)
        WorstRegion region;          // per-region tolerances only
        NCL::Rendering::Image diff;  // same size only: differing pixels magenta, the rest dim grey
        std::string summary;         // why it failed; empty when identical
    };

    inline Comparison Compare(const NCL::Rendering::Image& actual, const NCL::Rendering::Image& expected,
                              const Tolerance& tolerance) {
        using NCL::Rendering::Image;
        Comparison c;
        c.sameSize = expected.width == actual.width && expected.height == actual.height;
        if (!c.sameSize) {
            c.summary = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                        " differs from the golden's " + std::to_string(expected.width) + "x" +
                        std::to_string(expected.height);
            return c;
        }
        if (Hash(expected) == Hash(actual)) {
            c.passed = c.identical = true;
            c.fraction = 0.0;
            return c;
        }
        c.diff = Image(actual.width, actual.height);
        for (int y = 0; y < actual.height; ++y) {
            for (int x = 0; x < actual.width; ++x) {
                const std::uint8_t* a = actual.Pixel(x, y);
                const std::uint8_t* e = expected.Pixel(x, y);
                int worst = 0;
                for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(int(a[k]) - int(e[k])));
                std::uint8_t* d = c.diff.Pixel(x, y);
                const std::uint8_t grey = static_cast<std::uint8_t>((a[0] + a[1] + a[2]) / 12);
                const bool off = worst > tolerance.channelTolerance;
                d[0] = off ? 255 : grey, d[1] = off ? 0 : grey, d[2] = off ? 255 : grey, d[3] = 255;
                c.differing += off;
            }
        }
        c.fraction = static_cast<double>(c.differing) / (double(actual.width) * actual.height);
        const std::string pixels = std::to_string(c.differing) + " pixels differ by more than " +
                                   std::to_string(tolerance.channelTolerance);
        if (tolerance.window > 0) {
            c.region = WorstWindow(actual, expected, tolerance.window);
            c.passed = c.region.meanDifference <= tolerance.regionMeanTolerance;
            c.summary = "region differs: the " + std::to_string(tolerance.window) + "x" +
                        std::to_string(tolerance.window) + " window at (" + std::to_string(c.region.x) + ", " +
                        std::to_string(c.region.y) + ") differs in mean by " + std::to_string(c.region.meanDifference) +
                        ", allowed " + std::to_string(tolerance.regionMeanTolerance) + " (" + pixels + ")";
        } else {
            c.passed = c.fraction <= tolerance.maxDifferingFraction;
            c.summary = pixels + " (" + std::to_string(c.fraction * 100.0) + "%, allowed " +
                        std::to_string(tolerance.maxDifferingFraction * 100.0) + "%)";
        }
        if (c.passed) c.summary.clear();
        return c;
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

    // How a golden is written: committed files, so compressed hard.
    NCL::Rendering::PNGOptions GoldenPNGOptions();
}
