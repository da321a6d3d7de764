// The demo's own pictures against goldens: tests/Scripts/golden.txt (640x360) selects obb-2-4
// and casts its sight ray; its two screenshots, read back from the PNGs RunDemo wrote, are
// compared with tests/golden/demo-*.png (GoldenCompare.h: exact hash, else the driver's
// tolerance), and by what they must show on any driver (GoldenRegions.h), found through the pick
// map of the same view drawn here: obb-2-4 green and cube-3-6 magenta in demo-sight.png, the
// magenta sight ray between them; the yellow mouse ray in demo-side.png. The distances along the
// rays are ScriptDistanceTests' (derived apart from the engine). NCL_UPDATE_GOLDENS=1 rewrites
// the goldens.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "DemoSupport.h"
#include "GoldenCompare.h"
#include "GoldenRegions.h"
#include "PlainHits.h"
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

    NCL::Maths::Vector3 V(const glm::dvec3& v) { return NCL::Maths::Vector3(float(v.x), float(v.y), float(v.z)); }

    const GameObject* Named(const GameWorld& world, const std::string& name) {
        for (const auto& o : world.GetObjects()) {
            if (o->GetName() == name) return o.get();
        }
        return nullptr;
    }

    // The pictures' region checks: the game's world under golden.txt's two cameras, the pick map
    // of each drawn here (a renderer of our own, made after the demo's context has gone).
    void ExpectRegions(const Image& sight, const Image& side) {
        NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
        TutorialGame game;
        const GameWorld& world = game.GetWorld();
        const GameObject* obb = Named(world, "obb-2-4");
        const GameObject* cube = Named(world, "cube-3-6");
        ASSERT_TRUE(obb && cube);
        Camera& camera = game.GetWorld().GetMainCamera();
        camera.SetPosition(Vector3(-8, 22, 36)).SetPitch(-25).SetYaw(318);
        Image pick;
        Status s = renderer->RenderPickMap(world, pick);
        ASSERT_TRUE(s.IsOk()) << s.Message();
        // The demo draws the cursor at the click, over obb-2-4: its box is left out.
        const GoldenRegions::Box cursor{266 - 3, 175 - 3, 266 + 15, 175 + 22};
        EXPECT_TRUE(GoldenRegions::SelectionColoured(sight, pick, obb->GetWorldID(), GameTechRenderer::PickIDAt,
                                                     TutorialGame::SelectedColour, 0.9, cursor));
        EXPECT_TRUE(GoldenRegions::SelectionColoured(sight, pick, cube->GetWorldID(), GameTechRenderer::PickIDAt,
                                                     TutorialGame::SeenColour, 0.9, cursor));
        // A line's point is hidden where the camera ray of its pixel meets an object nearer
        // (PlainHits.h, not the engine's raycast); 0.25 allows for the pixel's width.
        auto unhidden = [&world](const Camera& c) {
            const glm::dmat4 view = PlainHits::View(c.GetPosition(), c.GetPitch(), c.GetYaw());
            return [&world, view](int x, int y, const glm::dvec3& point) {
                const PlainHits::GRay r = PlainHits::MouseRay(view, x, y);
                return glm::length(point - r.origin) <= PlainHits::Nearest(world, r, nullptr, "").t + 0.25;
            };
        };
        // The sight ray: obb-2-4's centre along its forward, to cube-3-6 at 6.672 (its start is
        // inside obb-2-4, a sphere hides its middle): the unhidden points.
        const Vector3 from = obb->GetTransform().GetPosition();
        const Vector3 forward = (obb->GetTransform().GetOrientation() * Vector3(0, 0, -1)).Normalised();
        const glm::dmat4 sightView = GoldenRegions::ViewProjection(camera, 640.0 / 360.0);
        EXPECT_TRUE(GoldenRegions::LineDrawn(sight, sightView, from, from + forward * 6.672f, Vector4(1, 0, 1, 1), 0.9,
                                             0.0, 1.0, unhidden(camera)))
            << "sight ray";
        // The mouse ray of pixel (266, 175), near plane to obb-2-4 at 27.637, seen from the side.
        const auto [origin, dir] = GoldenRegions::MouseRay(camera, 266, 175, 640, 360);
        camera.SetPosition(Vector3(40, 30, 40)).SetPitch(-20).SetYaw(60);
        EXPECT_TRUE(GoldenRegions::LineDrawn(side, GoldenRegions::ViewProjection(camera, 640.0 / 360.0), V(origin),
                                             V(origin + dir * 27.637), Debug::YELLOW, 0.9, 0.0, 1.0,
                                             unhidden(camera)))
            << "mouse ray from the side";
        // Proved red: cube-3-6 is not green; the sight ray is not yellow; the sight picture has
        // no yellow mouse ray where the side view puts it.
        EXPECT_FALSE(GoldenRegions::SelectionColoured(sight, pick, cube->GetWorldID(), GameTechRenderer::PickIDAt,
                                                      TutorialGame::SelectedColour, 0.9, cursor));
        EXPECT_FALSE(GoldenRegions::LineDrawn(sight, GoldenRegions::ViewProjection(camera, 640.0 / 360.0), V(origin),
                                              V(origin + dir * 27.637), Debug::YELLOW, 0.8));
    }
}

TEST(DemoGolden, SelectionAndSightRay_FrontAndSide) {
    //   demo-sight.png: obb-2-4 green, cube-3-6 magenta, the magenta sight ray between them
    //   demo-side.png:  the same moment from the side: the yellow mouse ray to obb-2-4
    NCL_DEMO_BACKEND_OR_SKIP(backend);
    DemoOptions options;
    options.script = DemoSupport::Script("golden.txt").string();
    options.outDir = DemoSupport::FreshOutDir("golden").string();
    options.gl = backend;  // no msaa given: 4x, or the most the driver has (softpipe: none)
    const DemoSupport::RunResult r = DemoSupport::Run(options);
    ASSERT_EQ(r.code, ExitStatus(ExitCode::Success)) << r.err;
    const std::string renderer = DemoGoldenTests::RendererFromLog(r.out);
    ASSERT_FALSE(renderer.empty()) << r.out;
    Image images[2];
    const char* names[2] = {"demo-sight", "demo-side"};
    for (int i = 0; i < 2; ++i) {
        SCOPED_TRACE(names[i]);
        const Status s = ReadImage(fs::path(options.outDir) / (std::string(names[i]) + ".png"), images[i]);
        ASSERT_TRUE(s.IsOk()) << s.Message();
        ASSERT_EQ(images[i].width, 640);
        ASSERT_EQ(images[i].height, 360);
        GoldenCompare::ExpectMatchesGolden(renderer, images[i], names[i]);
    }
    DemoGoldenTests::ExpectRegions(images[0], images[1]);
}
