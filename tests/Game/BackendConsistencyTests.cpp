// The same scene through egl-surfaceless and osmesa (both Mesa) gives identical pixels.
#include <gtest/gtest.h>

#include "GameRenderTestSupport.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

namespace BackendConsistencyTests {
    // Renders the clicked default scene with text, a ray and the cursor through `backend`.
    bool RenderThrough(const char* backend, Image& out, std::string& why) {
        auto ctx = RenderingTestSupport::TryCreate(backend, why);
        if (!ctx) return false;
        std::unique_ptr<GameTechRenderer> renderer;
        Status s = GameRenderTestSupport::CreateRenderer(*ctx, renderer);
        if (!s) {
            why = s.Message();
            return false;
        }
        TutorialGame game;
        GameRenderTestSupport::Click(game, Vector2(406, 244));
        Debug::DrawLine(Vector3(-20, 12, 40), Vector3(35, 10, -5), Debug::YELLOW);
        RenderFrameOptions f;
        f.cursor = Vector2(406, 244);
        s = renderer->Render(game.GetWorld(), f);
        if (s) s = renderer->ReadPixels(out);
        if (!s) {
            why = s.Message();
            return false;
        }
        return true;
    }
}

TEST(BackendConsistency, EglSurfacelessAndOSMesa_IdenticalPixels) {
    Image a;
    Image b;
    std::string why;
    if (!BackendConsistencyTests::RenderThrough("egl-surfaceless", a, why)) {
        if (RenderingTestSupport::BackendRequired("egl-surfaceless")) FAIL() << why;
        GTEST_SKIP() << "egl-surfaceless unavailable: " << why;
    }
    if (!BackendConsistencyTests::RenderThrough("osmesa", b, why)) {
        if (RenderingTestSupport::BackendRequired("osmesa")) FAIL() << why;
        GTEST_SKIP() << "osmesa unavailable: " << why;
    }
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    size_t differing = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        differing += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2] ||
                     a.rgba[i + 3] != b.rgba[i + 3];
    }
    EXPECT_EQ(differing, 0u) << "pixels that differ between egl-surfaceless and osmesa";
}
