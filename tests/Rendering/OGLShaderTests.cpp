// OGLShader: loading from files, and errors that name the file and line whatever the driver.
#include <gtest/gtest.h>

#include "OGLShader.h"
#include "RenderingTestSupport.h"

using namespace NCL::Rendering;

namespace OGLShaderTests {
    const std::filesystem::path kShaders = std::filesystem::path(NCL_RENDERING_TEST_DIR) / "Shaders";
}

TEST(ShaderLog, MesaLinesGetFileLineAndColumn) {
    EXPECT_EQ(FormatShaderLog("0:6(24): error: `vertexColor' undeclared\n", "a.frag"),
              "a.frag:6:24: error: `vertexColor' undeclared");
}

TEST(ShaderLog, NvidiaLinesGetFileAndLine) {
    EXPECT_EQ(FormatShaderLog("0(6) : error C1008: undefined variable \"vertexColor\"", "a.frag"),
              "a.frag:6: error C1008: undefined variable \"vertexColor\"");
}

TEST(ShaderLog, ReferenceCompilerLinesGetFileAndLine) {
    EXPECT_EQ(FormatShaderLog("ERROR: 0:6: 'vertexColor' : undeclared identifier \nWARNING: 0:2: x", "a.frag"),
              "a.frag:6: error: 'vertexColor' : undeclared identifier\na.frag:2: warning: x");
}

TEST(ShaderLog, OtherLinesArePrefixedAndBlankLinesDropped) {
    EXPECT_EQ(FormatShaderLog("\nerror: linking failed\n\n", "p"), "p: error: linking failed");
    EXPECT_EQ(FormatShaderLog("", "p"), "");
}

class ShaderOnEachBackend : public testing::TestWithParam<const char*> {};

TEST_P(ShaderOnEachBackend, GoodFilesCompileLinkAndExposeUniforms) {
    NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
    OGLShader shader(context->GL());
    const Status status = shader.Load(OGLShaderTests::kShaders / "colour.vert", OGLShaderTests::kShaders / "colour.frag");
    ASSERT_TRUE(status.IsOk()) << status.Message();
    EXPECT_TRUE(shader.IsLoaded());
    EXPECT_GE(shader.Uniform("brightness"), 0);
    EXPECT_EQ(shader.Uniform("noSuchUniform"), -1);
}

TEST_P(ShaderOnEachBackend, MissingFileIsNamedWithTheSystemReason) {
    NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
    OGLShader shader(context->GL());
    const auto missing = OGLShaderTests::kShaders / "missing.frag";
    const Status status = shader.Load(OGLShaderTests::kShaders / "colour.vert", missing);
    ASSERT_FALSE(status.IsOk());
    EXPECT_EQ(status.Message(), missing.string() + ": No such file or directory");
    EXPECT_FALSE(shader.IsLoaded());
}

TEST_P(ShaderOnEachBackend, CompileErrorNamesTheFileAndLine) {
    NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
    OGLShader shader(context->GL());
    const auto bad = OGLShaderTests::kShaders / "undeclared.frag";
    const Status status = shader.Load(OGLShaderTests::kShaders / "colour.vert", bad);
    ASSERT_FALSE(status.IsOk());
    EXPECT_EQ(status.Message().rfind(bad.string() + ": compile failed:\n", 0), 0u) << status.Message();
    EXPECT_NE(status.Message().find("\n" + bad.string() + ":6:"), std::string::npos) << status.Message();
    EXPECT_NE(status.Message().find("vertexColor"), std::string::npos) << status.Message();
}

TEST_P(ShaderOnEachBackend, LinkErrorNamesBothFiles) {
    NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
    OGLShader shader(context->GL());
    const auto vert = OGLShaderTests::kShaders / "colour.vert";
    const auto frag = OGLShaderTests::kShaders / "mismatch.frag";
    const Status status = shader.Load(vert, frag);
    ASSERT_FALSE(status.IsOk());
    EXPECT_EQ(status.Message().rfind(vert.string() + " + " + frag.string() + ": link failed", 0), 0u) << status.Message();
}

TEST_P(ShaderOnEachBackend, FailedReloadKeepsThePreviousProgram) {
    NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
    OGLShader shader(context->GL());
    ASSERT_TRUE(shader.Load(OGLShaderTests::kShaders / "colour.vert", OGLShaderTests::kShaders / "colour.frag").IsOk());
    const GLuint program = shader.Program();
    EXPECT_FALSE(shader.Load(OGLShaderTests::kShaders / "colour.vert", OGLShaderTests::kShaders / "undeclared.frag").IsOk());
    EXPECT_EQ(shader.Program(), program);
}

INSTANTIATE_TEST_SUITE_P(Backends, ShaderOnEachBackend, testing::ValuesIn(RenderingTestSupport::kConcreteBackends),
                         [](const testing::TestParamInfo<const char*>& info) {
                             std::string n = info.param;
                             std::erase(n, '-');
                             return n;
                         });
