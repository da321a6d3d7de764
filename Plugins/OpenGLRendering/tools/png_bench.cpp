// png-encode-bench: PNG encode time per 1280x720 frame, our settings against stb_image_write's
// defaults on the same frame in the same run, plus render and readback time when a headless GL
// context can be created.
//
//   png-encode-bench [--gl=auto|egl-device|egl-surfaceless|osmesa|none] [--frames=N] [--msaa=S] [--sweep]
//
// Two frames are encoded: a synthesised one (sky gradient, perspective checkerboard floor, shaded
// discs, thin lines: what the demo draws, without a GPU) and, with a context, the same kind of
// picture rendered by GL and read back. --sweep also times every filter and zlib strategy.
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "HeadlessContext.h"
#include "OffscreenFramebuffer.h"
#include "PNGWriter.h"
#include "StbDefaultEncoder.h"

using namespace NCL::Rendering;

namespace {
    constexpr int kWidth = 1280;
    constexpr int kHeight = 720;

    double MedianMilliseconds(int runs, const std::function<void()>& work) {
        std::vector<double> times;
        for (int i = 0; i < runs; ++i) {
            const auto start = std::chrono::steady_clock::now();
            work();
            const auto end = std::chrono::steady_clock::now();
            times.push_back(std::chrono::duration<double, std::milli>(end - start).count());
        }
        std::sort(times.begin(), times.end());
        return times[times.size() / 2];
    }

    struct Disc {
        float x, y, r;
        float red, green, blue;
    };
    constexpr Disc kDiscs[] = {{320, 420, 90, 0.9f, 0.2f, 0.2f}, {620, 380, 70, 0.2f, 0.8f, 0.3f},
                               {900, 450, 110, 0.25f, 0.35f, 0.9f}, {1100, 300, 50, 0.9f, 0.8f, 0.2f},
                               {180, 250, 40, 0.8f, 0.4f, 0.9f}};

    std::uint8_t Byte(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

    // A frame like the demo's: sky above the horizon, a checkerboard floor in perspective below,
    // Lambert-shaded discs standing in for spheres, and a few 2-pixel debug lines.
    Image SynthesiseFrame() {
        Image image(kWidth, kHeight);
        const float horizon = kHeight * 0.45f;
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                float r, g, b;
                if (y < horizon) {
                    const float t = y / horizon;
                    r = 0.35f + 0.3f * t;
                    g = 0.55f + 0.25f * t;
                    b = 0.9f;
                } else {
                    const float depth = 200.0f / (y - horizon + 1.0f);        // world z of this row
                    const float worldX = (x - kWidth * 0.5f) * depth / 300.0f;  // world x at that depth
                    const bool dark = (static_cast<int>(std::floor(worldX)) + static_cast<int>(std::floor(depth))) & 1;
                    const float fog = std::min(1.0f, depth / 60.0f);
                    const float base = dark ? 0.3f : 0.8f;
                    r = g = b = base * (1.0f - fog) + 0.7f * fog;
                }
                for (const Disc& d : kDiscs) {
                    const float dx = (x - d.x) / d.r;
                    const float dy = (y - d.y) / d.r;
                    const float rr = dx * dx + dy * dy;
                    if (rr <= 1.0f) {
                        const float nz = std::sqrt(1.0f - rr);
                        const float light = std::max(0.0f, -0.5f * dx - 0.6f * dy + 0.62f * nz);
                        r = d.red * (0.2f + 0.8f * light);
                        g = d.green * (0.2f + 0.8f * light);
                        b = d.blue * (0.2f + 0.8f * light);
                    }
                }
                std::uint8_t* p = image.Pixel(x, y);
                p[0] = Byte(r);
                p[1] = Byte(g);
                p[2] = Byte(b);
                p[3] = 255;
            }
        }
        for (int i = 0; i < 6; ++i) {  // debug rays
            const float x0 = 640, y0 = 700, x1 = 100.0f + 220.0f * i, y1 = 150;
            for (int s = 0; s <= 2000; ++s) {
                const float t = s / 2000.0f;
                const int x = static_cast<int>(x0 + (x1 - x0) * t);
                const int y = static_cast<int>(y0 + (y1 - y0) * t);
                for (int w = 0; w < 2; ++w) {
                    std::uint8_t* p = image.Pixel(std::min(x + w, kWidth - 1), y);
                    p[0] = 255;
                    p[1] = p[2] = 0;
                }
            }
        }
        return image;
    }

    // --- the same kind of picture through GL --------------------------------------------------
    constexpr const char* kVertexSource = R"(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec3 colour;
out vec3 vertexColour;
void main() { gl_Position = vec4(position, 0.0, 1.0); vertexColour = colour; }
)";
    constexpr const char* kFragmentSource = R"(#version 330 core
in vec3 vertexColour;
out vec4 fragColour;
void main() { fragColour = vec4(vertexColour, 1.0); }
)";

    struct Vertex {
        float x, y, r, g, b;
    };

    void PushPixel(std::vector<Vertex>& v, float px, float py, float r, float g, float b) {
        v.push_back({px / kWidth * 2.0f - 1.0f, 1.0f - py / kHeight * 2.0f, r, g, b});
    }

    std::vector<Vertex> BuildScene() {
        std::vector<Vertex> v;
        const float horizon = kHeight * 0.45f;
        auto quad = [&](float x0, float y0, float x1, float y1, float r0, float g0, float b0, float r1, float g1, float b1) {
            PushPixel(v, x0, y0, r0, g0, b0); PushPixel(v, x1, y0, r0, g0, b0); PushPixel(v, x1, y1, r1, g1, b1);
            PushPixel(v, x0, y0, r0, g0, b0); PushPixel(v, x1, y1, r1, g1, b1); PushPixel(v, x0, y1, r1, g1, b1);
        };
        quad(0, 0, kWidth, horizon, 0.35f, 0.55f, 0.9f, 0.65f, 0.8f, 0.9f);
        quad(0, horizon, kWidth, kHeight, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f, 0.7f);
        for (int row = 0; row < 24; ++row) {  // floor tiles between depth 4 and 28
            const float z0 = 4.0f + row, z1 = z0 + 1.0f;
            const float y0 = horizon + 200.0f / z1, y1 = horizon + 200.0f / z0;
            for (int col = -40; col < 40; ++col) {
                if (((col + row) & 1) == 0) {
                    continue;
                }
                const float c = 0.3f;
                const float xa0 = kWidth * 0.5f + col * 300.0f / z1, xa1 = kWidth * 0.5f + (col + 1) * 300.0f / z1;
                const float xb0 = kWidth * 0.5f + col * 300.0f / z0, xb1 = kWidth * 0.5f + (col + 1) * 300.0f / z0;
                PushPixel(v, xa0, y0, c, c, c); PushPixel(v, xa1, y0, c, c, c); PushPixel(v, xb1, y1, c, c, c);
                PushPixel(v, xa0, y0, c, c, c); PushPixel(v, xb1, y1, c, c, c); PushPixel(v, xb0, y1, c, c, c);
            }
        }
        for (const Disc& d : kDiscs) {
            constexpr int segments = 64;
            for (int s = 0; s < segments; ++s) {
                const float a0 = 6.2831853f * s / segments, a1 = 6.2831853f * (s + 1) / segments;
                PushPixel(v, d.x - 0.3f * d.r, d.y - 0.3f * d.r, d.red, d.green, d.blue);
                PushPixel(v, d.x + d.r * std::cos(a0), d.y + d.r * std::sin(a0), d.red * 0.2f, d.green * 0.2f, d.blue * 0.2f);
                PushPixel(v, d.x + d.r * std::cos(a1), d.y + d.r * std::sin(a1), d.red * 0.2f, d.green * 0.2f, d.blue * 0.2f);
            }
        }
        return v;
    }

    GLuint CompileProgram(const GLFunctions& gl) {
        auto compile = [&](GLenum type, const char* source) {
            const GLuint shader = gl.glCreateShader(type);
            gl.glShaderSource(shader, 1, &source, nullptr);
            gl.glCompileShader(shader);
            return shader;
        };
        const GLuint vs = compile(GL_VERTEX_SHADER, kVertexSource);
        const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentSource);
        const GLuint program = gl.glCreateProgram();
        gl.glAttachShader(program, vs);
        gl.glAttachShader(program, fs);
        gl.glLinkProgram(program);
        gl.glDeleteShader(vs);
        gl.glDeleteShader(fs);
        GLint linked = 0;
        gl.glGetProgramiv(program, GL_LINK_STATUS, &linked);
        return linked ? program : 0;
    }

    // Median time of each variant, the variants' runs interleaved so that they share whatever
    // else the machine is doing.
    std::vector<double> InterleavedMedians(int runs, const std::vector<std::function<void()>>& variants) {
        std::vector<std::vector<double>> times(variants.size());
        for (int i = 0; i < runs; ++i) {
            for (size_t v = 0; v < variants.size(); ++v) {
                const auto start = std::chrono::steady_clock::now();
                variants[v]();
                const auto end = std::chrono::steady_clock::now();
                times[v].push_back(std::chrono::duration<double, std::milli>(end - start).count());
            }
        }
        std::vector<double> medians;
        for (auto& t : times) {
            std::sort(t.begin(), t.end());
            medians.push_back(t[t.size() / 2]);
        }
        return medians;
    }

    void Report(const char* label, const Image& frame, int frames) {
        const PNGOptions defaults;
        PNGOptions twoChunks = defaults;
        twoChunks.deflateChunks = 2;
        PNGOptions oneChunk = defaults;
        oneChunk.deflateChunks = 1;
        std::vector<std::uint8_t> ours, two, four, reference;
        const std::vector<double> ms = InterleavedMedians(
            frames, {[&] { (void)EncodePNG(frame, ours, defaults); }, [&] { (void)EncodePNG(frame, two, twoChunks); },
                     [&] { (void)EncodePNG(frame, four, oneChunk); },
                     [&] { Tools::EncodeWithStbDefaults(frame, reference); }});
        std::printf("%s frame %dx%d:\n", label, frame.width, frame.height);
        std::printf("  encode, ours (filter %d, zlib level %d, strategy %d, %d chunks): %8.2f ms/frame  %8zu bytes\n",
                    defaults.filter, defaults.zlibLevel, defaults.zlibStrategy, defaults.deflateChunks, ms[0], ours.size());
        std::printf("  encode, ours with 2 parallel deflate chunks:       %8.2f ms/frame  %8zu bytes\n", ms[1], two.size());
        std::printf("  encode, ours as one deflate stream:                %8.2f ms/frame  %8zu bytes\n", ms[2], four.size());
        std::printf("  encode, stb defaults (filter search, level 8):     %8.2f ms/frame  %8zu bytes\n", ms[3], reference.size());
        std::printf("  speed-up over stb defaults: %.1fx (2 chunks %.1fx, one stream %.1fx)\n", ms[3] / ms[0], ms[3] / ms[1],
                    ms[3] / ms[2]);
    }

    void Sweep(const Image& frame, int frames) {
        std::printf("  sweep (filter, zlib level, strategy: ms, bytes):\n");
        const char* strategies[] = {"default", "filtered", "huffman", "rle"};
        for (int strategy : {Z_DEFAULT_STRATEGY, Z_RLE}) {
            for (int level : {1, 6}) {
                for (int filter = 0; filter <= 4; ++filter) {
                    std::vector<std::uint8_t> png;
                    const PNGOptions options{filter, level, strategy};
                    const double ms = MedianMilliseconds(frames, [&] { (void)EncodePNG(frame, png, options); });
                    std::printf("    filter %d level %d %-8s %8.2f ms %8zu bytes\n", filter, level, strategies[strategy], ms, png.size());
                }
            }
        }
    }
}

int main(int argc, char** argv) {
    std::string backend = "auto";
    int frames = 20;
    int samples = 1;
    bool sweep = false;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg.rfind("--gl=", 0) == 0) {
            backend = std::string(arg.substr(5));
        } else if (arg.rfind("--frames=", 0) == 0) {
            frames = std::max(1, std::atoi(argv[i] + 9));
        } else if (arg.rfind("--msaa=", 0) == 0) {
            samples = std::max(1, std::atoi(argv[i] + 7));
        } else if (arg == "--sweep") {
            sweep = true;
        } else {
            std::fprintf(stderr, "usage: %s [--gl=%s|none] [--frames=N] [--msaa=S] [--sweep]\n", argv[0],
                         std::string(BackendNameList()).c_str());
            return 2;
        }
    }

    const Image synthetic = SynthesiseFrame();
    Report("synthesised", synthetic, frames);
    if (sweep) {
        Sweep(synthetic, std::max(3, frames / 4));
    }

    if (backend == "none") {
        return 0;
    }
    HeadlessContextResult created = CreateHeadlessContext(backend);
    if (!created.context) {
        std::printf("no GL context, render and readback not measured:\n%s\n", created.status.Message().c_str());
        return 0;
    }
    const GLFunctions& gl = created.context->GL();
    std::printf("GL: %s\n", created.context->Info().Describe().c_str());
    OffscreenFramebuffer target(gl);
    if (Status made = target.Create(kWidth, kHeight, samples); !made) {
        std::printf("framebuffer: %s\n", made.Message().c_str());
        return 1;
    }
    const GLuint program = CompileProgram(gl);
    if (!program) {
        std::printf("shader program failed to link\n");
        return 1;
    }
    const std::vector<Vertex> scene = BuildScene();
    GLuint vao = 0;
    GLuint vbo = 0;
    gl.glGenVertexArrays(1, &vao);
    gl.glBindVertexArray(vao);
    gl.glGenBuffers(1, &vbo);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.size() * sizeof(Vertex)), scene.data(), GL_STATIC_DRAW);
    gl.glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(2 * sizeof(float)));
    gl.glEnableVertexAttribArray(0);
    gl.glEnableVertexAttribArray(1);

    auto draw = [&] {
        target.Bind();
        gl.glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glUseProgram(program);
        gl.glBindVertexArray(vao);
        gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.size()));
        gl.glFinish();
    };
    Image rendered;
    draw();
    (void)target.Read(rendered);  // warm-up
    const double renderMs = MedianMilliseconds(frames, draw);
    const double readMs = MedianMilliseconds(frames, [&] { (void)target.Read(rendered); });
    std::printf("rendered frame (%d triangles, %dx MSAA): render %.2f ms/frame, readback+flip %.2f ms/frame\n",
                static_cast<int>(scene.size() / 3), samples, renderMs, readMs);
    Report("rendered", rendered, frames);
    if (sweep) {
        Sweep(rendered, std::max(3, frames / 4));
    }
    gl.glDeleteBuffers(1, &vbo);
    gl.glDeleteVertexArrays(1, &vao);
    gl.glDeleteProgram(program);
    return 0;
}
