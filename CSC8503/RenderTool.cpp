// render-scene: renders the default TutorialGame world to a PNG (one picture, or N for timing),
// or times frames at several sizes (--bench). Usage() lists the options; docs/rendering.md says
// what each does. Exit codes: 0 written; 1 bad arguments; 2 no GL context; 3 renderer failed;
// 4 writing failed.
#include "GameLoop.h"
#include "GameTechRenderer.h"
#include "HeadlessContext.h"
#include "PNGWriter.h"
#include "TutorialGame.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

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
                     "                    [--msaa N] [--assets DIR]\n"
                     "       render-scene --bench [--sizes WxH,WxH,...] [--frames N] [--msaa N] [--gl ...]\n",
                     std::string(BackendNameList()).c_str());
        return 1;
    }

    bool ParseFloat(const char* s, float& out) {
        char* end = nullptr;
        out = std::strtof(s, &end);
        return end != s && *end == '\0';
    }

    double Ms(std::chrono::steady_clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

    // One frame's steps, each timed to glFinish so that llvmpipe's threads have finished it.
    struct FrameTimes {
        double draw = 0, resolve = 0, read = 0, encode = 0;
        double Frame() const { return draw + resolve + read; }  // the picture in memory
    };

    double Median(std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    }

    // `frames` frames of `draw`, after two that warm caches and compile shader variants; the
    // median of each step.
    Status TimeFrames(GameTechRenderer& r, const GLFunctions& gl, int frames, const std::function<Status(int)>& draw,
                      bool encode, FrameTimes& out) {
        std::vector<double> d, rs, rd, en;
        Image image;
        std::vector<std::uint8_t> png;
        for (int f = -2; f < frames; ++f) {
            const auto t0 = std::chrono::steady_clock::now();
            Status s = draw(f);
            gl.glFinish();
            const auto t1 = std::chrono::steady_clock::now();
            r.ResolveFrame();
            gl.glFinish();
            const auto t2 = std::chrono::steady_clock::now();
            if (s) s = r.ReadResolvedPixels(image);
            const auto t3 = std::chrono::steady_clock::now();
            if (s && encode) s = EncodePNG(image, png);
            const auto t4 = std::chrono::steady_clock::now();
            if (!s) return s;
            if (f >= 0) {
                d.push_back(Ms(t1 - t0));
                rs.push_back(Ms(t2 - t1));
                rd.push_back(Ms(t3 - t2));
                en.push_back(Ms(t4 - t3));
            }
        }
        out = {Median(d), Median(rs), Median(rd), Median(en)};
        return Status::Ok();
    }

    std::string LoadAverage() {
        double load[3] = {0, 0, 0};
        char text[64];
        std::snprintf(text, sizeof text, "%.2f %.2f %.2f", load[0], load[1], load[2]);
        if (getloadavg(load, 3) == 3) std::snprintf(text, sizeof text, "%.2f %.2f %.2f", load[0], load[1], load[2]);
        return text;
    }

    // Per size: a fresh renderer and the default world clicked at the centre (selection, ray,
    // text and cursor drawn, as a demo screenshot after a click). Cases:
    //   floor    RenderEmptyFrame: clear, resolve, readback of an empty frame;
    //   static   the same world and overlays every frame (every pass skipped);
    //   cursor   the cursor moves 1 px a frame (the picture comes from its copy, overlays drawn);
    //   camera   the camera's yaw alternates by 0.01 degree (the world redrawn, shadow map kept);
    //   object   one object alternates by 0.01 units (shadow map and world redrawn).
    int RunBench(HeadlessContext& ctx, GameTechRendererOptions options, const std::vector<std::array<int, 2>>& sizes,
                 int frames) {
        const GLFunctions& gl = ctx.GL();
#if defined(NDEBUG)
        const char* asserts = "off";
#else
        const char* asserts = "on";
#endif
#if defined(__OPTIMIZE__)
        const char* optimised = "optimised";
#else
        const char* optimised = "not optimised";
#endif
        const char* threads = std::getenv("LP_NUM_THREADS");
        std::printf("render-scene --bench: %d frames per row (median), %dx MSAA, shadow map %d^2, build %s, asserts "
                    "%s, LP_NUM_THREADS=%s, load average %s\n",
                    frames, options.samples, options.shadowMapSize, optimised, asserts, threads ? threads : "(unset)",
                    LoadAverage().c_str());
        std::printf("all times ms per frame; frame = render + resolve + readback; ratio = frame / floor's frame; "
                    "screenshot = frame + PNG encode\n");
        std::printf("%-9s %-7s %8s %8s %8s %8s %8s %7s %10s\n", "size", "case", "render", "resolve", "readback",
                    "frame", "encode", "ratio", "screenshot");
        for (const auto& size : sizes) {
            options.width = size[0];
            options.height = size[1];
            std::unique_ptr<GameTechRenderer> r;
            if (Status s = GameTechRenderer::Create(ctx, options, r); !s) {
                std::fprintf(stderr, "render-scene: %s\n", s.Message().c_str());
                return 3;
            }
            TutorialGame game;
            const Vector2 centre(static_cast<float>(size[0]) * 0.5f, static_cast<float>(size[1]) * 0.5f);
            GameLoop loop(game, Vector2(static_cast<float>(size[0]), static_cast<float>(size[1])));
            InputState input;
            input.keyboard.SetKeyState(KeyboardKeys::Q, true);
            loop.Step(1.0f / 60.0f, input);
            input.UpdateFrameState();
            input.keyboard.SetKeyState(KeyboardKeys::Q, false);
            input.mouse.SetAbsolutePosition(centre);
            input.mouse.SetButtonState(MouseButtons::LEFT, true);
            loop.Step(1.0f / 60.0f, input);
            GameWorld& world = game.GetWorld();
            Camera& camera = world.GetMainCamera();
            const float yaw = camera.GetYaw();
            GameObject* moved = nullptr;
            for (const auto& o : world.GetObjects()) {
                if (o->GetLayer() != GameLayer::Floor && o->GetBoundingVolume()) {
                    moved = o.get();
                    break;
                }
            }
            const Vector3 home = moved ? moved->GetTransform().GetPosition() : Vector3();
            RenderFrameOptions frame;
            frame.cursor = centre;
            auto odd = [](int f) { return f % 2 != 0; };
            const std::pair<const char*, std::function<Status(int)>> cases[] = {
                {"floor", [&](int) { return r->RenderEmptyFrame(); }},
                {"static", [&](int) { return r->Render(world, frame); }},
                {"cursor", [&](int f) {
                     RenderFrameOptions f2 = frame;
                     f2.cursor = centre + Vector2(static_cast<float>(f % 2 + 1), 0.0f);
                     return r->Render(world, f2);
                 }},
                {"camera", [&](int f) {
                     camera.SetYaw(yaw + (odd(f) ? 0.01f : 0.0f));
                     Status s = r->Render(world, frame);
                     camera.SetYaw(yaw);
                     return s;
                 }},
                {"object", [&](int f) {
                     if (moved) moved->GetTransform().SetPosition(home + Vector3(odd(f) ? 0.01f : 0.0f, 0, 0));
                     Status s = r->Render(world, frame);
                     if (moved) moved->GetTransform().SetPosition(home);
                     return s;
                 }},
            };
            FrameTimes floor;
            for (const auto& [name, draw] : cases) {
                FrameTimes t;
                if (Status s = TimeFrames(*r, gl, frames, draw, std::strcmp(name, "floor") != 0, t); !s) {
                    std::fprintf(stderr, "render-scene: %s: %s\n", name, s.Message().c_str());
                    return 3;
                }
                if (std::strcmp(name, "floor") == 0) floor = t;
                char label[32];
                std::snprintf(label, sizeof label, "%dx%d", size[0], size[1]);
                std::printf("%-9s %-7s %8.2f %8.2f %8.2f %8.2f %8.2f %6.2fx %10.2f\n", label, name, t.draw, t.resolve,
                            t.read, t.Frame(), t.encode, t.Frame() / std::max(floor.Frame(), 1e-6), t.Frame() + t.encode);
            }
            std::printf("%-9s passes drawn: shadow map %d (%d^2), world %d\n", "", r->ShadowPassesDrawn(), r->ShadowMapSide(),
                        r->ScenePassesDrawn());
        }
        std::printf("load average after: %s\n", LoadAverage().c_str());
        return 0;
    }

    // "64x64,640x360" into sizes; false on anything else.
    bool ParseSizes(const char* text, std::vector<std::array<int, 2>>& sizes) {
        sizes.clear();
        std::stringstream in(text);
        std::string item;
        while (std::getline(in, item, ',')) {
            int w = 0, h = 0;
            char extra = 0;
            if (std::sscanf(item.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384) {
                return false;
            }
            sizes.push_back({w, h});
        }
        return !sizes.empty();
    }
}

int main(int argc, char** argv) {
    std::string outPath;
    std::string backend = "auto";
    std::string pickPath;
    int width = 1280;
    int height = 720;
    int frames = 0;  // 0: not given
    bool bench = false;
    std::vector<std::array<int, 2>> sizes = {{64, 64}, {640, 360}, {1280, 720}};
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
        } else if (arg == "--bench") {
            bench = true;
        } else if (arg == "--sizes") {
            const char* v = next();
            if (!v || !ParseSizes(v, sizes)) return Usage("--sizes needs WxH[,WxH...], e.g. 64x64,1280x720");
        } else if (arg == "--msaa") {
            const char* v = next();
            if (!v || (options.samples = std::atoi(v)) < 1 || options.samples > 64) {
                return Usage("--msaa needs a sample count 1..64");
            }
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
    if (bench && !outPath.empty()) {
        return Usage("--bench writes no picture: no output path");
    }
    if (!bench && outPath.empty()) {
        return Usage("no output path");
    }

    HeadlessContextResult created = CreateHeadlessContext(backend);
    if (!created.context) {
        std::fprintf(stderr, "render-scene: %s\n", created.status.Message().c_str());
        return 2;
    }
    std::printf("%s\n", created.context->Info().Describe().c_str());
    if (bench) {
        options.floorLayer = GameLayer::Floor;
        return RunBench(*created.context, options, sizes, frames > 0 ? frames : 20);
    }
    if (frames == 0) {
        frames = 1;
    }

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
    double resolveMs = 0.0;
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
            renderer->ResolveFrame();
            created.context->GL().glFinish();
        }
        const auto t1b = std::chrono::steady_clock::now();
        if (s) {
            s = renderer->ReadResolvedPixels(image);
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
            resolveMs += Ms(t1b - t1);
            readMs += Ms(t2 - t1b);
            encodeMs += Ms(t3 - t2);
        }
    }
    const int counted = frames > 1 ? frames - 1 : 1;
    std::printf("%dx%d, %d frame(s): render %.2f ms, resolve %.2f ms, readback %.2f ms, PNG encode %.2f ms per frame\n",
                width, height, counted, renderMs / counted, resolveMs / counted, readMs / counted, encodeMs / counted);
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
