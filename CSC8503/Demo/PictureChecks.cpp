#include "PictureChecks.h"

#include "GameTechRenderer.h"
#include "ImageCompare.h"
#include "ImageReader.h"
#include "PNGWriter.h"

#include <filesystem>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Rendering;
namespace fs = std::filesystem;

namespace {
    std::string Quoted(const std::string& name) { return name.empty() ? "nothing" : "'" + name + "'"; }
}

PictureCheck NCL::CSC8503::CheckImageExpectation(const Commands::ExpectImage& expect, const std::string& scriptFile,
                                                 const std::string& pictureStem, const Image& frame,
                                                 const std::string& glRenderer, bool updateGoldens) {
    PictureCheck r;
    const fs::path golden = (fs::path(scriptFile).parent_path() / expect.golden).lexically_normal();
    if (updateGoldens) {
        std::error_code ec;
        fs::create_directories(golden.parent_path(), ec);
        if (Status s = WritePNG(golden, frame, GoldenCompare::GoldenPNGOptions()); !s) {
            r.error = s.Message();
            return r;
        }
        r.passed = true;
        r.why = "updated golden " + golden.string();
        return r;
    }
    const GoldenCompare::Tolerance tolerance =
        expect.tolerance ? GoldenCompare::Tolerance{*expect.tolerance, GoldenCompare::SameDriver.channelTolerance}
                         : GoldenCompare::ToleranceFor(glRenderer);
    const std::string& stem = pictureStem;
    Image expected;
    if (Status s = ReadImage(golden, expected); !s) {
        r.why = s.Message() + " (--update-goldens writes it)";
        r.pictures.emplace_back(stem + ".actual.png", frame);
        return r;
    }
    GoldenCompare::Comparison c = GoldenCompare::Compare(frame, expected, tolerance);
    if (c.passed) {
        r.passed = true;
        r.why = c.identical ? "identical to " + golden.string() : c.summary;
        return r;
    }
    r.why = golden.string() + ": " + c.summary;
    r.pictures.emplace_back(stem + ".actual.png", frame);
    r.pictures.emplace_back(stem + ".expected.png", std::move(expected));
    if (c.sameSize) {
        r.pictures.emplace_back(stem + ".diff.png", std::move(c.diff));
    }
    return r;
}

PictureCheck NCL::CSC8503::CheckPickExpectation(const Commands::ExpectPick& expect, const Image& pickMap,
                                                const GameWorld& world) {
    PictureCheck r;
    const int x = expect.x;
    const int y = expect.y;
    const int id = GameTechRenderer::PickIDAt(pickMap, x, y);
    const GameObject* o = id >= 0 ? world.GetObjectByID(id) : nullptr;
    const std::string actual = o ? o->GetName() : "";
    r.passed = actual == expect.object;
    r.why = "the pick map at (" + std::to_string(x) + ", " + std::to_string(y) + ") shows " + Quoted(actual) +
            ", expected " + Quoted(expect.object);
    return r;
}
