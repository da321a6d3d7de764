#pragma once
// Golden-image comparison, for the renderer's fixed scenes, the demo's pictures and the scripts'
// `expect image` alike (moved here from tests/Game/GoldenCompare.h, which keeps the GoogleTest
// wrapper). Pass on an exact hash match of the decoded RGBA; otherwise by a tolerance, by
// default the one of the driver that drew it:
//  - Mesa llvmpipe (the goldens' driver): at most 0.05% of pixels differ by more than 2 in any
//    channel;
//  - any other driver (a GPU): at most 2% of pixels differ by more than 32. Rasterisation rules,
//    MSAA sample positions and shadow-map filtering differ between drivers along edges and
//    shadow borders; a wrong colour, object, ray or text line changes far more than 2%.
// NCL_UPDATE_GOLDENS=1 asks for goldens to be rewritten; under CI=true that is refused.
#include "Image.h"
#include "PNGWriter.h"

#include <cstdint>
#include <string>

namespace GoldenCompare {
    struct Tolerance {
        double maxDifferingFraction;
        int channelTolerance;
    };
    constexpr Tolerance SameDriver{0.0005, 2};   // llvmpipe, as the goldens were made
    constexpr Tolerance OtherDriver{0.02, 32};

    Tolerance ToleranceFor(const std::string& glRenderer);

    // FNV-1a 64 over width, height (each byte interleaved) and pixels.
    std::uint64_t Hash(const NCL::Rendering::Image& image);

    bool UpdateAsked();       // NCL_UPDATE_GOLDENS=1
    bool UnderCI();           // CI=true
    // NCL_UPDATE_GOLDENS=1 rewrites goldens, except under CI=true (.ci/run): there it is refused,
    // as a rewrite would make every golden pass.
    bool UpdateRequested();

    // How a golden is written: committed files, so compressed hard.
    NCL::Rendering::PNGOptions GoldenPNGOptions();

    struct Comparison {
        bool passed = false;
        bool sameSize = false;
        bool identical = false;      // the hashes matched
        int differing = 0;           // pixels with a channel off by more than channelTolerance
        double fraction = 1.0;       // differing / pixels (1 when the sizes differ)
        NCL::Rendering::Image diff;  // same size only: differing pixels magenta, the rest dim grey
        // "N pixels differ by more than T (F%, allowed A%)" or "size WxH differs from the golden's WxH";
        // empty when identical.
        std::string summary;
    };
    Comparison Compare(const NCL::Rendering::Image& actual, const NCL::Rendering::Image& expected,
                       const Tolerance& tolerance);
}
