// The off-screen framebuffer through each backend: a fixed scene, read back with row 0 at the
// top, identical pixels from every backend, multisampling resolved.
//
// The scene, 64x32 pixels, seen with row 0 at the top:
//   +----------------+----------------+   clear colour (0.2, 0.4, 0.6) = (51, 102, 153)
//   |  red (far)   +-+-------+        |   red: the top-left quadrant, at depth 0.5
//   |              | green (near)     |   green: the middle half, at depth -0.5, drawn first,
//   +--------------+-+-------+--------+          so it must win where they overlap
//   |              +---------+     /| |   a colour-interpolated triangle bottom right, for
//   |                             /_| |   comparing backends on interpolation and edges
//   +---------------------------------+
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "OffscreenFramebuffer.h"
#include "RenderingTestSupport.h"

namespace OffscreenFramebufferTests {
    using namespace NCL::Rendering;

    constexpr int kWidth = 64;
    constexpr int kHeight = 32;

    constexpr const char* kVertexSource = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 colour;
out vec3 vertexColour;
void main() { gl_Position = vec4(position, 1.0); vertexColour = colour; }
)";
    constexpr const char* kFragmentSource = R"(#version 330 core
in vec3 vertexColour;
out vec4 fragColour;
void main() { fragColour = vec4(vertexColour, 1.0); }
)";

    struct Vertex {
        float x, y, z, r, g, b;
    };

    void Quad(std::vector<Vertex>& v, float x0, float y0, float x1, float y1, float z, float r, float g, float b) {
        v.insert(v.end(), {{x0, y0, z, r, g, b}, {x1, y0, z, r, g, b}, {x1, y1, z, r, g, b},
                           {x0, y0, z, r, g, b}, {x1, y1, z, r, g, b}, {x0, y1, z, r, g, b}});
    }

    std::vector<Vertex> Scene() {
        std::vector<Vertex> v;
        Quad(v, -0.5f, -0.5f, 0.5f, 0.5f, -0.5f, 0, 1, 0);  // near green first
        Quad(v, -1.0f, 0.0f, 0.0f, 1.0f, 0.5f, 1, 0, 0);    // far red, top-left
        v.insert(v.end(), {{0.55f, -0.95f, 0, 1, 0, 1}, {0.95f, -0.95f, 0, 0, 1, 1}, {0.95f, -0.3f, 0, 1, 1, 0}});
        return v;
    }

    GLuint Shader(const GLFunctions& gl, GLenum type, const char* source) {
        const GLuint shader = gl.glCreateShader(type);
        gl.glShaderSource(shader, 1, &source, nullptr);
        gl.glCompileShader(shader);
        GLint ok = 0;
        gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        EXPECT_TRUE(ok) << "test shader failed to compile";
        return shader;
    }

    // Draws the scene into a fresh framebuffer with `samples` and reads it back.
    Image Render(HeadlessContext& context, int samples) {
        const GLFunctions& gl = context.GL();
        OffscreenFramebuffer target(gl);
        const Status created = target.Create(kWidth, kHeight, samples);
        EXPECT_TRUE(created.IsOk()) << created.Message();
        if (!created) {
            return {};
        }
        const GLuint vs = Shader(gl, GL_VERTEX_SHADER, kVertexSource);
        const GLuint fs = Shader(gl, GL_FRAGMENT_SHADER, kFragmentSource);
        const GLuint program = gl.glCreateProgram();
        gl.glAttachShader(program, vs);
        gl.glAttachShader(program, fs);
        gl.glLinkProgram(program);
        gl.glDeleteShader(vs);
        gl.glDeleteShader(fs);

        const std::vector<Vertex> scene = Scene();
        GLuint vao = 0;
        GLuint vbo = 0;
        gl.glGenVertexArrays(1, &vao);
        gl.glBindVertexArray(vao);
        gl.glGenBuffers(1, &vbo);
        gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
        gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.size() * sizeof(Vertex)), scene.data(), GL_STATIC_DRAW);
        gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
        gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(3 * sizeof(float)));
        gl.glEnableVertexAttribArray(0);
        gl.glEnableVertexAttribArray(1);

        target.Bind();
        gl.glEnable(GL_DEPTH_TEST);
        gl.glDepthFunc(GL_LESS);
        gl.glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
        gl.glClearDepth(1.0);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glUseProgram(program);
        gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.size()));

        Image image;
        const Status read = target.Read(image);
        EXPECT_TRUE(read.IsOk()) << read.Message();
        EXPECT_EQ(gl.glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        gl.glDeleteBuffers(1, &vbo);
        gl.glDeleteVertexArrays(1, &vao);
        gl.glDeleteProgram(program);
        return image;
    }

    std::array<int, 4> At(const Image& image, int x, int y) {
        const std::uint8_t* p = image.Pixel(x, y);
        return {p[0], p[1], p[2], p[3]};
    }

    constexpr std::array<int, 4> kClear = {51, 102, 153, 255};
    constexpr std::array<int, 4> kRed = {255, 0, 0, 255};
    constexpr std::array<int, 4> kGreen = {0, 255, 0, 255};

    // Interior pixels, well away from every edge, so they hold with or without multisampling.
    void ExpectReferenceColours(const Image& image) {
        ASSERT_EQ(image.width, kWidth);
        ASSERT_EQ(image.height, kHeight);
        EXPECT_EQ(At(image, 2, 2), kRed) << "top-left must be red: rows not flipped?";
        EXPECT_EQ(At(image, 2, 29), kClear) << "bottom-left is the clear colour";
        EXPECT_EQ(At(image, 61, 2), kClear) << "top-right is the clear colour";
        EXPECT_EQ(At(image, 20, 11), kGreen) << "near green must win over far red: depth test";
        EXPECT_EQ(At(image, 40, 20), kGreen);
        EXPECT_EQ(At(image, 10, 12), kRed);
    }

    bool SameImage(const Image& a, const Image& b, std::string& where) {
        if (a.width != b.width || a.height != b.height) {
            where = "sizes differ";
            return false;
        }
        int differing = 0;
        for (int y = 0; y < a.height; ++y) {
            for (int x = 0; x < a.width; ++x) {
                if (At(a, x, y) != At(b, x, y)) {
                    if (differing++ == 0) {
                        where = "first at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
                    }
                }
            }
        }
        where += ", " + std::to_string(differing) + " pixels differ";
        return differing == 0;
    }

    class FramebufferOnEachBackend : public testing::TestWithParam<const char*> {};

    TEST_P(FramebufferOnEachBackend, ReferenceSceneHasTopLeftOriginAndWorkingDepth) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OffscreenFramebufferTests::ExpectReferenceColours(OffscreenFramebufferTests::Render(*context, 1));
    }

    TEST_P(FramebufferOnEachBackend, FourTimesMultisampledSceneResolvesToTheSameInterior) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        const Image multisampled = OffscreenFramebufferTests::Render(*context, 4);
        OffscreenFramebufferTests::ExpectReferenceColours(multisampled);
        const Image single = OffscreenFramebufferTests::Render(*context, 1);
        EXPECT_NE(multisampled.rgba, single.rgba) << "the triangle's diagonal edge should be antialiased";
    }

    TEST_P(FramebufferOnEachBackend, SameSceneTwiceGivesIdenticalPixels) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        const Image first = OffscreenFramebufferTests::Render(*context, 4);
        const Image second = OffscreenFramebufferTests::Render(*context, 4);
        EXPECT_EQ(first.rgba, second.rgba);
    }

    TEST_P(FramebufferOnEachBackend, TooManySamplesIsAnErrorNamingTheLimit) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OffscreenFramebuffer target(context->GL());
        const Status status = target.Create(16, 16, 1000);
        ASSERT_FALSE(status.IsOk());
        EXPECT_NE(status.Message().find("GL_MAX_SAMPLES"), std::string::npos) << status.Message();
    }

    TEST_P(FramebufferOnEachBackend, ZeroSizeIsAnErrorAndReadBeforeCreateToo) {
        NCL_CREATE_CONTEXT_OR_SKIP(context, GetParam());
        OffscreenFramebuffer target(context->GL());
        EXPECT_FALSE(target.Create(0, 16).IsOk());
        Image image;
        EXPECT_FALSE(target.Read(image).IsOk());
    }

    INSTANTIATE_TEST_SUITE_P(Backends, FramebufferOnEachBackend, testing::ValuesIn(RenderingTestSupport::kConcreteBackends),
                             [](const testing::TestParamInfo<const char*>& info) {
                                 std::string n = info.param;
                                 std::erase(n, '-');
                                 return n;
                             });

    TEST(FramebufferAcrossBackends, EveryWorkingBackendGivesIdenticalPixels) {
        struct Rendered {
            std::string backend;
            std::string renderer;
            Image single;
            Image multisampled;
        };
        std::vector<Rendered> results;
        std::string unavailable;
        for (const char* name : RenderingTestSupport::kConcreteBackends) {
            std::string why;
            auto context = RenderingTestSupport::TryCreate(name, why);
            if (!context) {
                if (RenderingTestSupport::BackendRequired(name)) {
                    ADD_FAILURE() << "required backend " << name << " failed: " << why;
                }
                unavailable += std::string(" ") + name;
                continue;
            }
            results.push_back({name, context->Info().renderer, OffscreenFramebufferTests::Render(*context, 1),
                               OffscreenFramebufferTests::Render(*context, 4)});
        }
        if (results.size() < 2) {
            GTEST_SKIP() << "fewer than two backends work here; unavailable:" << unavailable;
        }
        // Pixels are compared only between backends on the same driver (GL_RENDERER): different drivers
        // may rasterise differently. When no two backends share a driver nothing is compared, and the
        // test says so as a skip (CI fails on it unless tests/skip-allowlist.txt lists it).
        int compared = 0;
        std::string notCompared;
        for (size_t i = 0; i < results.size(); ++i) {
            for (size_t j = i + 1; j < results.size(); ++j) {
                if (results[i].renderer != results[j].renderer) {
                    notCompared += " " + results[i].backend + " (" + results[i].renderer + ") vs " + results[j].backend +
                                   " (" + results[j].renderer + ");";
                    continue;
                }
                ++compared;
                std::string where;
                EXPECT_TRUE(OffscreenFramebufferTests::SameImage(results[i].single, results[j].single, where))
                    << results[i].backend << " vs " << results[j].backend << ": " << where;
                EXPECT_TRUE(OffscreenFramebufferTests::SameImage(results[i].multisampled, results[j].multisampled, where))
                    << results[i].backend << " vs " << results[j].backend << " (4x MSAA): " << where;
            }
        }
        if (!notCompared.empty()) {
            std::printf("different drivers, not compared:%s\n", notCompared.c_str());
        }
        if (compared == 0) {
            GTEST_SKIP() << "no two working backends share a driver, nothing compared:" << notCompared;
        }
        RecordProperty("compared_pairs", compared);
    }
}  // namespace OffscreenFramebufferTests
