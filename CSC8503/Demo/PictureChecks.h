#pragma once
// The script's picture checks: `expect image GOLDEN.png [TOLERANCE]` (the latest frame against a
// golden, with the project's comparison, Plugins/FileIO/ImageCompare.h) and `expect pick X Y NAME`
// (the pick map at a pixel). GL-free: the caller draws and reads the pictures.
#include "GameWorld.h"
#include "Image.h"
#include "ScriptCommand.h"

#include <string>
#include <utility>
#include <vector>

namespace NCL::CSC8503 {
    struct PictureCheck {
        bool passed = false;
        std::string why;     // what was found (on failure) or done ("updated golden ...")
        std::string error;   // non-empty: the golden could not be written (--update-goldens), exit 4
        // To write into --out on failure, by name: <stem>.actual.png, <stem>.expected.png and
        // (same size only) <stem>.diff.png, <stem> the one the output plan gave the line
        // (FailurePictureStems, OutputPlan.h).
        std::vector<std::pair<std::string, Rendering::Image>> pictures;
    };

    // The golden is `expect.golden` relative to the folder of `scriptFile`. Tolerance: the
    // command's (a fraction of pixels that may differ by more than 2 in a channel) or, without
    // one, the driver's (GoldenCompare::ToleranceFor(glRenderer)). With `updateGoldens` the frame
    // is written as the golden instead (compressed as goldens are) and the check passes.
    PictureCheck CheckImageExpectation(const Commands::ExpectImage& expect, const std::string& scriptFile,
                                       const std::string& pictureStem, const Rendering::Image& frame,
                                       const std::string& glRenderer, bool updateGoldens);

    // The object whose world ID the pick map shows at (expect.x, expect.y), by name; "none" is
    // the background.
    PictureCheck CheckPickExpectation(const Commands::ExpectPick& expect, const Rendering::Image& pickMap,
                                      const GameWorld& world);
}
