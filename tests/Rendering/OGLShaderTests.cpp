// OGLShader: loading from files, and errors that name the file and line whatever the driver.
#include <gtest/gtest.h>

#include "OGLShader.h"
#include "RenderingTestSupport.h"

namespace OGLShaderTests {
    using namespace NCL::Rendering;

    const std::filesystem::path kShaders = std::filesystem::path(NCL_RENDERING_TEST_DIR) / "Shaders";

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
        const Status status = shader.Load(OGLShaderTests::kShaders, "colour.vert", "colour.frag");
        ASSERT_TRUE(status.IsOk()) << status.Message();
        EXPECT_TRUE(shader.IsLoaded());
        EXPECT_GE(shader.Uniform("brightness"), 0);
        EXPECT_EQ(shader.Uniform("noSuchUniform"), -1);
    }

    TEST_P(ShaderOnEachBackend, MissingFileIsNamedWithTheSystemReason) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OGLShader shader(context->GL());
        const auto missing = OGLShaderTests::kShaders / "missing.frag";
        const Status status = shader.Load(OGLShaderTests::kShaders, "colour.vert", "missing.frag");
        ASSERT_FALSE(status.IsOk());
        EXPECT_EQ(status.Message(), missing.string() + ": No such file or directory");
        EXPECT_FALSE(shader.IsLoaded());
    }

    TEST_P(ShaderOnEachBackend, CompileErrorNamesTheFileAndLine) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OGLShader shader(context->GL());
        const auto bad = OGLShaderTests::kShaders / "undeclared.frag";
        const Status status = shader.Load(OGLShaderTests::kShaders, "colour.vert", "undeclared.frag");
        ASSERT_FALSE(status.IsOk());
        EXPECT_EQ(status.Message().rfind(bad.string() + ":6:", 0), 0u) << status.Message();
        EXPECT_NE(status.Message().find("vertexColor"), std::string::npos) << status.Message();
    }

    TEST_P(ShaderOnEachBackend, LinkErrorNamesBothFiles) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OGLShader shader(context->GL());
        const auto vert = OGLShaderTests::kShaders / "colour.vert";
        const auto frag = OGLShaderTests::kShaders / "mismatch.frag";
        const Status status = shader.Load(OGLShaderTests::kShaders, "colour.vert", "mismatch.frag");
        ASSERT_FALSE(status.IsOk());
        EXPECT_EQ(status.Message().rfind(vert.string() + " + " + frag.string() + ": link failed", 0), 0u) << status.Message();
    }

    TEST_P(ShaderOnEachBackend, FailedReloadKeepsThePreviousProgram) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OGLShader shader(context->GL());
        ASSERT_TRUE(shader.Load(OGLShaderTests::kShaders, "colour.vert", "colour.frag").IsOk());
        const GLuint program = shader.Program();
        EXPECT_FALSE(shader.Load(OGLShaderTests::kShaders, "colour.vert", "undeclared.frag").IsOk());
        EXPECT_EQ(shader.Program(), program);
    }

    // vertex -> geometry (pass-through triangle, max_vertices = 3) -> fragment.
    namespace OGLShaderTests {
        constexpr const char* kGeomVertex = "#version 330 core\n"
                                            "layout(location = 0) in vec3 position;\n"
                                            "out vec3 vertexColour;\n"
                                            "void main() { gl_Position = vec4(position, 1.0); vertexColour = position; }\n";
        constexpr const char* kGeometry = "#version 330 core\n"
                                          "layout(triangles) in;\n"
                                          "layout(triangle_strip, max_vertices = 3) out;\n"
                                          "in vec3 vertexColour[];\n"
                                          "out vec3 geometryColour;\n"
                                          "void main() {\n"
                                          "    for (int i = 0; i < 3; ++i) {\n"
                                          "        gl_Position = gl_in[i].gl_Position;\n"
                                          "        geometryColour = vertexColour[i];\n"
                                          "        EmitVertex();\n"
                                          "    }\n"
                                          "    EndPrimitive();\n"
                                          "}\n";
        constexpr const char* kBadGeometry = "#version 330 core\n"
                                             "layout(triangles) in;\n"
                                             "layout(triangle_strip, max_vertices = 3) out;\n"
                                             "void main() {\n"
                                             "    EmitVertex() oops;\n"
                                             "}\n";
        constexpr const char* kGeomFragment = "#version 330 core\n"
                                              "in vec3 geometryColour;\n"
                                              "uniform float brightness;\n"
                                              "out vec4 fragColour;\n"
                                              "void main() { fragColour = vec4(geometryColour * brightness, 1.0); }\n";
    }

    TEST_P(ShaderOnEachBackend, GeometrySourceLinksBetweenVertexAndFragment) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OGLShader shader(context->GL());
        const Status status = shader.LoadSource(OGLShaderTests::kGeomVertex, "g.vert", OGLShaderTests::kGeomFragment,
                                                "g.frag", OGLShaderTests::kGeometry, "g.geom");
        ASSERT_TRUE(status.IsOk()) << status.Message();
        EXPECT_GE(shader.Uniform("brightness"), 0);
        // Only a program with a geometry stage answers GL_GEOMETRY_VERTICES_OUT (max_vertices).
        GLint verticesOut = 0;
        context->GL().glGetProgramiv(shader.Program(), GL_GEOMETRY_VERTICES_OUT, &verticesOut);
        EXPECT_EQ(verticesOut, 3);
    }

    TEST_P(ShaderOnEachBackend, GeometryCompileErrorNamesTheGeometryAndKeepsTheProgram) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OGLShader shader(context->GL());
        ASSERT_TRUE(shader.LoadSource(OGLShaderTests::kGeomVertex, "g.vert", OGLShaderTests::kGeomFragment, "g.frag",
                                      OGLShaderTests::kGeometry, "g.geom")
                        .IsOk());
        const GLuint program = shader.Program();
        const Status status = shader.LoadSource(OGLShaderTests::kGeomVertex, "g.vert", OGLShaderTests::kGeomFragment,
                                                "g.frag", OGLShaderTests::kBadGeometry, "bad.geom");
        ASSERT_FALSE(status.IsOk());
        EXPECT_EQ(status.Message().rfind("bad.geom:5:", 0), 0u) << status.Message();
        EXPECT_EQ(shader.Program(), program);
    }

    TEST_P(ShaderOnEachBackend, MissingGeometryFileIsNamedWithTheSystemReason) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OGLShader shader(context->GL());
        const Status status = shader.Load(kShaders, "colour.vert", "colour.frag", "missing.geom");
        ASSERT_FALSE(status.IsOk());
        EXPECT_EQ(status.Message(), (kShaders / "missing.geom").string() + ": No such file or directory");
        EXPECT_FALSE(shader.IsLoaded());
    }

    INSTANTIATE_TEST_SUITE_P(Backends, ShaderOnEachBackend, testing::ValuesIn(RenderingTestSupport::kConcreteBackends),
                             [](const testing::TestParamInfo<const char*>& info) {
                                 std::string n = info.param;
                                 std::erase(n, '-');
                                 return n;
                             });
}  // namespace OGLShaderTests
