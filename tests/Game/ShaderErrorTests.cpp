// Shader failures name the file and the line: a missing file gives "<path>: <strerror>", a
// syntax error "<path>:<line>[:<column>]: <driver message>"; the renderer passes them on.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "GameRenderTestSupport.h"
#include "OGLShader.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

namespace ShaderErrorTests {
    std::filesystem::path TempShaderDir(const std::string& name) {
        const auto dir = std::filesystem::path(NCL_TEST_OUTPUT_DIR) / "shader-tests" / name;
        std::filesystem::create_directories(dir);
        return dir;
    }

    void Write(const std::filesystem::path& path, const char* text) {
        std::ofstream(path) << text;
    }

    constexpr const char* GoodVertex = "#version 330 core\nlayout(location = 0) in vec3 position;\n"
                                       "void main() { gl_Position = vec4(position, 1.0); }\n";
}

TEST(ShaderLog, MesaFormat_FileLineAndColumn) {
    EXPECT_EQ(FormatShaderLog("0:12(5): error: syntax error, unexpected IDENTIFIER\n", "Assets/Shaders/scene.frag"),
              "Assets/Shaders/scene.frag:12:5: error: syntax error, unexpected IDENTIFIER");
}

TEST(ShaderLog, NvidiaAndOtherFormats_FileAndLine) {
    EXPECT_EQ(FormatShaderLog("0(7) : error C0000: syntax error, unexpected '}'", "a.vert"),
              "a.vert:7: error C0000: syntax error, unexpected '}'");
    EXPECT_EQ(FormatShaderLog("ERROR: 0:3: 'foo' : undeclared identifier\n", "b.frag"),
              "b.frag:3: error: 'foo' : undeclared identifier");
    EXPECT_EQ(FormatShaderLog("something without a place\n\n", "c.geom"), "c.geom: something without a place");
}

TEST(ShaderErrors, MissingFile_NamesPathAndReason) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    const auto dir = ShaderErrorTests::TempShaderDir("missing");
    ShaderErrorTests::Write(dir / "ok.vert", ShaderErrorTests::GoodVertex);
    std::filesystem::remove(dir / "absent.frag");
    OGLShader shader(ctx->GL());
    const Status s = shader.Load(dir, "ok.vert", "absent.frag");
    ASSERT_FALSE(s.IsOk());
    EXPECT_EQ(s.Message(), (dir / "absent.frag").string() + ": " + std::strerror(ENOENT));
    EXPECT_EQ(shader.Program(), 0u);
}

TEST(ShaderErrors, SyntaxError_NamesFileAndLine) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    const auto dir = ShaderErrorTests::TempShaderDir("syntax");
    ShaderErrorTests::Write(dir / "ok.vert", ShaderErrorTests::GoodVertex);
    ShaderErrorTests::Write(dir / "bad.frag",
                            "#version 330 core\n"
                            "out vec4 colour;\n"
                            "void main() {\n"
                            "    colour = vec4(1.0) oops;\n"
                            "}\n");
    OGLShader shader(ctx->GL());
    const Status s = shader.Load(dir, "ok.vert", "bad.frag");
    ASSERT_FALSE(s.IsOk());
    // Mesa adds the column ("bad.frag:4:24: error: ..."), NVIDIA does not ("bad.frag:4: error ...").
    const std::string expectedStart = (dir / "bad.frag").string() + ":4:";
    EXPECT_EQ(s.Message().substr(0, expectedStart.size()), expectedStart) << s.Message();
    EXPECT_NE(s.Message().find("error"), std::string::npos) << s.Message();
}

TEST(ShaderErrors, GeometrySyntaxError_NamesTheGeometryFile) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    const auto dir = ShaderErrorTests::TempShaderDir("geometry");
    ShaderErrorTests::Write(dir / "ok.vert", ShaderErrorTests::GoodVertex);
    ShaderErrorTests::Write(dir / "ok.frag", "#version 330 core\nout vec4 colour;\nvoid main() { colour = vec4(1.0); }\n");
    ShaderErrorTests::Write(dir / "bad.geom",
                            "#version 330 core\n"
                            "layout(triangles) in;\n"
                            "layout(triangle_strip, max_vertices = 3) out;\n"
                            "void main() { EmitVertex() oops; }\n");
    OGLShader shader(ctx->GL());
    const Status s = shader.Load(dir, "ok.vert", "ok.frag", "bad.geom");
    ASSERT_FALSE(s.IsOk());
    const std::string expectedStart = (dir / "bad.geom").string() + ":4:";
    EXPECT_EQ(s.Message().substr(0, expectedStart.size()), expectedStart) << s.Message();
    EXPECT_EQ(shader.Program(), 0u);
}

TEST(ShaderErrors, RendererWithoutAssets_NamesTheShaderFile) {
    NCL_GAME_RENDERER_OR_SKIP(ctx, renderer);
    GameTechRendererOptions options;
    options.width = 64;
    options.height = 36;
    options.assetDir = ShaderErrorTests::TempShaderDir("no-assets");
    std::unique_ptr<GameTechRenderer> other;
    const Status s = GameTechRenderer::Create(*ctx, options, other);
    ASSERT_FALSE(s.IsOk());
    EXPECT_EQ(other, nullptr);
    EXPECT_NE(s.Message().find("Shaders/scene.vert: "), std::string::npos) << s.Message();
}
