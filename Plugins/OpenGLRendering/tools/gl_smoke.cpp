// gl-smoke: clears an off-screen framebuffer, draws one triangle and writes a PNG through each
// headless backend, printing what each backend turned out to be.
//
//   gl-smoke [--gl=auto|egl-device|egl-surfaceless|osmesa|all] [--out=DIR] [--msaa=S]
//
// The default is "all": every concrete backend in turn, each to DIR/gl-smoke-<backend>.png, and
// a final line saying whether the backends that worked gave identical pixels. NCL_GL applies
// only to --gl=auto.
// Exit status: 0 success; 1 a PNG could not be written or the framebuffer failed; 2 usage;
// 3 no backend could create a context (the message names each one and why).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "HeadlessContext.h"
#include "OGLShader.h"
#include "OffscreenFramebuffer.h"
#include "PNGWriter.h"

using namespace NCL::Rendering;

namespace {
    constexpr const char* kVertexSource = R"(#version 330 core
const vec2 corners[3] = vec2[3](vec2(-0.6, -0.6), vec2(0.6, -0.6), vec2(0.0, 0.7));
const vec3 colours[3] = vec3[3](vec3(1.0, 0.2, 0.2), vec3(0.2, 1.0, 0.2), vec3(0.2, 0.3, 1.0));
out vec3 vertexColour;
void main() { gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0); vertexColour = colours[gl_VertexID]; }
)";
    constexpr const char* kFragmentSource = R"(#version 330 core
in vec3 vertexColour;
out vec4 fragColour;
void main() { fragColour = vec4(vertexColour, 1.0); }
)";

    // 0 on success, else the exit status.
    int Smoke(HeadlessContext& context, int samples, const std::string& path, Image& out) {
        const GLFunctions& gl = context.GL();
        OffscreenFramebuffer target(gl);
        if (Status made = target.Create(640, 360, samples); !made) {
            std::fprintf(stderr, "gl-smoke: %s\n", made.Message().c_str());
            return 1;
        }
        OGLShader shader(gl);
        if (Status loaded = shader.LoadSource(kVertexSource, "gl-smoke.vert", kFragmentSource, "gl-smoke.frag"); !loaded) {
            std::fprintf(stderr, "gl-smoke: %s\n", loaded.Message().c_str());
            return 1;
        }
        GLuint vao = 0;
        gl.glGenVertexArrays(1, &vao);
        gl.glBindVertexArray(vao);
        target.Bind();
        gl.glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        shader.Bind();
        gl.glDrawArrays(GL_TRIANGLES, 0, 3);
        gl.glDeleteVertexArrays(1, &vao);
        if (Status read = target.Read(out); !read) {
            std::fprintf(stderr, "gl-smoke: %s\n", read.Message().c_str());
            return 1;
        }
        if (Status written = WritePNG(path, out); !written) {
            std::fprintf(stderr, "gl-smoke: %s\n", written.Message().c_str());
            return 1;
        }
        return 0;
    }
}

int main(int argc, char** argv) {
    std::string backend = "all";
    std::string outDir = ".";
    int samples = 4;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg.rfind("--gl=", 0) == 0) {
            backend = std::string(arg.substr(5));
        } else if (arg.rfind("--out=", 0) == 0) {
            outDir = std::string(arg.substr(6));
        } else if (arg.rfind("--msaa=", 0) == 0) {
            samples = std::atoi(argv[i] + 7);
        } else {
            std::fprintf(stderr, "usage: %s [--gl=%s|all] [--out=DIR] [--msaa=S]\n", argv[0],
                         std::string(BackendNameList()).c_str());
            return 2;
        }
    }
    std::vector<std::string> names;
    if (backend == "all") {
        names = {"egl-device", "egl-surfaceless", "osmesa"};
    } else if (ParseBackendName(backend)) {
        names = {backend};
    } else {
        std::fprintf(stderr, "gl-smoke: unknown GL backend '%s' (expected one of %s|all)\n", backend.c_str(),
                     std::string(BackendNameList()).c_str());
        return 2;
    }

    std::vector<Image> images;
    std::string failures;
    int status = 0;
    for (const std::string& name : names) {
        HeadlessContextResult created =
            name == "auto" ? CreateHeadlessContext(name) : CreateHeadlessContext(name, nullptr, {});
        if (!created.context) {
            failures += created.status.Message() + "\n";
            std::printf("%-16s unavailable\n", name.c_str());
            continue;
        }
        const std::string used(BackendName(created.context->Backend()));
        const std::string path = outDir + "/gl-smoke-" + used + ".png";
        Image image;
        if (const int result = Smoke(*created.context, samples, path, image); result != 0) {
            status = result;
            continue;
        }
        std::printf("%-16s %s\n%-16s wrote %s\n", used.c_str(), created.context->Info().Describe().c_str(), "", path.c_str());
        images.push_back(std::move(image));
    }
    if (images.empty() && status == 0) {
        std::fprintf(stderr, "gl-smoke: no backend could create a context:\n%s", failures.c_str());
        return 3;
    }
    if (!failures.empty()) {
        std::printf("unavailable backends:\n%s", failures.c_str());
    }
    if (images.size() > 1) {
        bool same = true;
        for (const Image& image : images) {
            same = same && image.rgba == images.front().rgba;
        }
        std::printf("%zu backends: pixels %s\n", images.size(), same ? "identical" : "DIFFER");
    }
    return status;
}
