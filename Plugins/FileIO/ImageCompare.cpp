#include "ImageCompare.h"

#include <algorithm>
#include <cstdlib>

using NCL::Rendering::Image;

GoldenCompare::Tolerance GoldenCompare::ToleranceFor(const std::string& glRenderer) {
    return glRenderer.find("llvmpipe") != std::string::npos ? SameDriver : OtherDriver;
}

std::uint64_t GoldenCompare::Hash(const Image& image) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](std::uint8_t b) { h = (h ^ b) * 1099511628211ull; };
    for (int shift = 0; shift < 32; shift += 8) {
        mix(static_cast<std::uint8_t>(image.width >> shift));
        mix(static_cast<std::uint8_t>(image.height >> shift));
    }
    for (std::uint8_t b : image.rgba) mix(b);
    return h;
}

bool GoldenCompare::UpdateAsked() {
    const char* v = std::getenv("NCL_UPDATE_GOLDENS");
    return v && std::string(v) == "1";
}

bool GoldenCompare::UnderCI() {
    const char* v = std::getenv("CI");
    return v && std::string(v) == "true";
}

bool GoldenCompare::UpdateRequested() { return UpdateAsked() && !UnderCI(); }

NCL::Rendering::PNGOptions GoldenCompare::GoldenPNGOptions() {
    NCL::Rendering::PNGOptions small;
    small.filter = -1;
    small.zlibLevel = 9;
    small.zlibStrategy = 0;
    return small;
}

GoldenCompare::Comparison GoldenCompare::Compare(const Image& actual, const Image& expected, const Tolerance& tolerance) {
    Comparison r;
    r.sameSize = expected.width == actual.width && expected.height == actual.height;
    if (r.sameSize && Hash(expected) == Hash(actual)) {
        r.passed = r.identical = true;
        r.differing = 0;
        r.fraction = 0.0;
        return r;
    }
    if (!r.sameSize) {
        r.summary = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                    " differs from the golden's " + std::to_string(expected.width) + "x" +
                    std::to_string(expected.height);
        return r;
    }
    const int channelTolerance = tolerance.channelTolerance;
    r.diff = Image(actual.width, actual.height);
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            const std::uint8_t* a = actual.Pixel(x, y);
            const std::uint8_t* e = expected.Pixel(x, y);
            int worst = 0;
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(e[c])));
            std::uint8_t* d = r.diff.Pixel(x, y);
            const std::uint8_t grey = static_cast<std::uint8_t>((a[0] + a[1] + a[2]) / 12);
            d[0] = worst > channelTolerance ? 255 : grey;
            d[1] = worst > channelTolerance ? 0 : grey;
            d[2] = worst > channelTolerance ? 255 : grey;
            d[3] = 255;
            r.differing += worst > channelTolerance;
        }
    }
    const double pixels = static_cast<double>(actual.width) * actual.height;
    r.fraction = pixels > 0 ? r.differing / pixels : 0.0;
    r.passed = r.fraction <= tolerance.maxDifferingFraction;
    r.summary = std::to_string(r.differing) + " pixels differ by more than " + std::to_string(channelTolerance) + " (" +
                std::to_string(r.fraction * 100.0) + "%, allowed " +
                std::to_string(tolerance.maxDifferingFraction * 100.0) + "%)";
    return r;
}
