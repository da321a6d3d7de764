// The demo's own pictures against goldens: tests/Scripts/golden.txt (640x360) selects obb-2-4
// and casts its sight ray; its two screenshots, read back from the PNGs RunDemo wrote, are
// compared with tests/golden/demo-*.png (GoldenCompare.h: exact hash, else <= 0.05% of pixels
// differing by more than 2). NCL_UPDATE_GOLDENS=1 rewrites the goldens.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "DemoSupport.h"
#include "GoldenCompare.h"
#include "ImageReader.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;
namespace fs = std::filesystem;

namespace DemoGoldenTests {
    // GL_RENDERER from the demo's "OpenGL: <backend>: <renderer> (<vendor>), OpenGL ..." line.
    std::string RendererFromLog(const std::string& out) {
        std::smatch m;
        static const std::regex line("OpenGL: [^:]+: ([^\n]*)");
        return std::regex_search(out, m, line) ? std::string(m[1]) : std::string();
    }
}

TEST(DemoGolden, SelectionAndSightRay_FrontAndSide) {
    //   demo-sight.png: obb-2-4 green, cube-3-6 magenta, the magenta sight ray between them
    //   demo-side.png:  the same moment from the side: the yellow mouse ray to obb-2-4
    NCL_DEMO_BACKEND_OR_SKIP(backend);
    DemoOptions options;
    options.script = DemoSupport::Script("golden.txt").string();
    options.outDir = DemoSupport::FreshOutDir("golden").string();
    options.gl = backend;
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    ASSERT_EQ(r.code, ExitSuccess) << r.err;
    const std::string renderer = DemoGoldenTests::RendererFromLog(r.out);
    ASSERT_FALSE(renderer.empty()) << r.out;
    for (const char* name : {"demo-sight", "demo-side"}) {
        SCOPED_TRACE(name);
        Image image;
        const Status s = ReadImage(fs::path(options.outDir) / (std::string(name) + ".png"), image);
        ASSERT_TRUE(s.IsOk()) << s.Message();
        EXPECT_EQ(image.width, 640);
        EXPECT_EQ(image.height, 360);
        GoldenCompare::ExpectMatchesGolden(renderer, image, name);
    }
}
