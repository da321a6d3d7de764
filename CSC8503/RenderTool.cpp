// render-scene: renders the default TutorialGame world to a PNG (one picture, or N for timing).
//
//   render-scene OUT.png [--gl auto|egl-device|egl-surfaceless|osmesa] [--size WxH]
//                [--click X Y] [--cursor X Y] [--camera X Y Z PITCH YAW] [--pick-map PICK.png]
//                [--frames N] [--assets DIR]
//
// --click enters select mode and left-clicks pixel (X, Y) (the selected object turns green and
// the ray is drawn); the cursor is drawn there too unless --cursor says otherwise. --camera moves
// the camera after the click (pitch and yaw in degrees), so that the clicked ray is seen from
// the side. --frames N
// renders N times and prints the mean render, readback and PNG encode times.
// Exit codes: 0 written; 1 bad arguments; 2 no GL context; 3 renderer failed; 4 writing failed.
#include "GameLoop.h"
#include "GameTechRenderer.h"
#include "HeadlessContext.h"
#include "PNGWriter.h"
#include "TutorialGame.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

namespace {
    int Usage(const char* message) {
        std::fprintf(stderr, "render-scene: %s\n", message);
        std::fprintf(stderr,
                     "usage: render-scene OUT.png [--gl %s] [--size WxH] [--click X Y] [--cursor X Y]\n"
                     "                    [--camera X Y Z PITCH YAW] [--pick-map PICK.png] [--frames N]\n"
                     "                    [--assets DIR]\n",
                     std::string(BackendNameList()).c_str());
        return 1;
    }

    bool ParseFloat(const char* s, float& out) {
        char* end = nullptr;
        out = std::strtof(s, &end);
        return end != s && *end == '\0';
    }

    double Ms(std::chrono::steady_clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }
}

int main(int argc, char** argv) {
    std::string outPath;
    std::string backend = "auto";
    std::string pickPath;
    int width = 1280;
    int height = 720;
    int frames = 1;
    std::optional<Vector2> click;
    std::optional<Vector2> cursor;
    bool cursorGiven = false;
    std::optional<std::array<float, 5>> cameraAfter;
    GameTechRendererOptions options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (arg == "--gl") {
            const char* v = next();
            if (!v) return Usage("--gl needs a backend name");
            backend = v;
        } else if (arg == "--size") {
            const char* v = next();
            if (!v || std::sscanf(v, "%dx%d", &width, &height) != 2 || width < 1 || height < 1 || width > 16384 ||
                height > 16384) {
                return Usage("--size needs WxH, e.g. 1280x720");
            }
        } else if (arg == "--click" || arg == "--cursor") {
            const char* x = next();
            const char* y = next();
            Vector2 p;
            if (!x || !y || !ParseFloat(x, p.x) || !ParseFloat(y, p.y)) {
                return Usage((arg + " needs X Y in pixels").c_str());
            }
            (arg == "--click" ? click : cursor) = p;
            cursorGiven = cursorGiven || arg == "--cursor";
        } else if (arg == "--camera") {
            std::array<float, 5> c{};
            for (float& value : c) {
                const char* v = next();
                if (!v || !ParseFloat(v, value)) return Usage("--camera needs X Y Z PITCH YAW");
            }
            cameraAfter = c;
        } else if (arg == "--pick-map") {
            const char* v = next();
            if (!v) return Usage("--pick-map needs a path");
            pickPath = v;
        } else if (arg == "--frames") {
            const char* v = next();
            if (!v || (frames = std::atoi(v)) < 1) return Usage("--frames needs a count >= 1");
        } else if (arg == "--assets") {
            const char* v = next();
            if (!v) return Usage("--assets needs a directory");
            options.assetDir = v;
        } else if (arg == "-h" || arg == "--help") {
            Usage("renders the default TutorialGame world to a PNG");
            return 0;
        } else if (!arg.empty() && arg[0] == '-') {
            return Usage(("unknown option " + arg).c_str());
        } else if (outPath.empty()) {
            outPath = arg;
        } else {
            return Usage(("unexpected argument " + arg).c_str());
        }
    }
    if (outPath.empty()) {
        return Usage("no output path");
    }

    HeadlessContextResult created = CreateHeadlessContext(backend);
    if (!created.context) {
        std::fprintf(stderr, "render-scene: %s\n", created.status.Message().c_str());
        return 2;
    }
    std::printf("%s\n", created.context->Info().Describe().c_str());

    options.width = width;
    options.height = height;
    options.floorLayer = GameLayer::Floor;
    std::unique_ptr<GameTechRenderer> renderer;
    if (Status s = GameTechRenderer::Create(*created.context, options, renderer); !s) {
        std::fprintf(stderr, "render-scene: %s\n", s.Message().c_str());
        return 3;
    }

    TutorialGame game;
    GameLoop loop(game, Vector2(static_cast<float>(width), static_cast<float>(height)));
    InputState input;
    const float dt = 1.0f / 60.0f;
    if (click) {
        input.keyboard.SetKeyState(KeyboardKeys::Q, true);  // select mode
        loop.Step(dt, input);
        input.UpdateFrameState();
        input.keyboard.SetKeyState(KeyboardKeys::Q, false);
        input.mouse.SetAbsolutePosition(*click);
        input.mouse.SetButtonState(MouseButtons::LEFT, true);
        if (!cursor) {
            cursor = click;
        }
    }
    loop.Step(dt, input);
    if (click && game.GetSelectedObject()) {
        std::printf("clicked (%g, %g): selected %s\n", click->x, click->y, game.GetSelectedObject()->GetName().c_str());
    } else if (click) {
        std::printf("clicked (%g, %g): nothing hit\n", click->x, click->y);
    }

    if (cameraAfter) {
        const auto& c = *cameraAfter;
        game.GetWorld().GetMainCamera().SetPosition(Vector3(c[0], c[1], c[2])).SetPitch(c[3]).SetYaw(c[4]);
        if (cursor && !cursorGiven) {
            cursor.reset();  // the clicked pixel means nothing from the new viewpoint
        }
    }

    RenderFrameOptions frame;
    frame.cursor = cursor;
    Image image;
    std::vector<std::uint8_t> png;
    double renderMs = 0.0;
    double readMs = 0.0;
    double encodeMs = 0.0;
    for (int f = 0; f < frames; ++f) {
        const auto t0 = std::chrono::steady_clock::now();
        Status s = renderer->Render(game.GetWorld(), frame);
        if (s) {
            created.context->GL().glFinish();
        }
        const auto t1 = std::chrono::steady_clock::now();
        if (s) {
            s = renderer->ReadPixels(image);
        }
        const auto t2 = std::chrono::steady_clock::now();
        if (s) {
            s = EncodePNG(image, png);
        }
        const auto t3 = std::chrono::steady_clock::now();
        if (!s) {
            std::fprintf(stderr, "render-scene: %s\n", s.Message().c_str());
            return 3;
        }
        if (f > 0 || frames == 1) {  // the first of several frames warms caches and is not counted
            renderMs += Ms(t1 - t0);
            readMs += Ms(t2 - t1);
            encodeMs += Ms(t3 - t2);
        }
    }
    const int counted = frames > 1 ? frames - 1 : 1;
    std::printf("%dx%d, %d frame(s): render %.2f ms, readback %.2f ms, PNG encode %.2f ms per frame\n", width, height,
                counted, renderMs / counted, readMs / counted, encodeMs / counted);
    if (Status s = WritePNG(outPath, image); !s) {
        std::fprintf(stderr, "render-scene: %s\n", s.Message().c_str());
        return 4;
    }
    std::printf("wrote %s\n", outPath.c_str());
    if (!pickPath.empty()) {
        Image pick;
        if (Status s = renderer->RenderPickMap(game.GetWorld(), pick); !s) {
            std::fprintf(stderr, "render-scene: %s\n", s.Message().c_str());
            return 3;
        }
        if (Status s = WritePNG(pickPath, pick); !s) {
            std::fprintf(stderr, "render-scene: %s\n", s.Message().c_str());
            return 4;
        }
        std::printf("wrote %s\n", pickPath.c_str());
    }
    return 0;
}
