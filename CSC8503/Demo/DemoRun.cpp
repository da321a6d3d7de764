// The demo's frame loop: script -> input -> TutorialGame -> rays, log, pictures, expectations.
#include "DemoRun.h"

#include "EventLog.h"
#include "Expectations.h"
#include "GameTechRenderer.h"
#include "HeadlessContext.h"
#include "AtomicFile.h"
#include "PNGWriter.h"
#include "SceneJson.h"
#include "ScriptRunner.h"
#include "TutorialGame.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#ifndef NCL_ASSET_DIR
#define NCL_ASSET_DIR "Assets/"
#endif

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Rendering;
namespace fs = std::filesystem;

namespace {
    struct RunTotals {
        std::int64_t frames = 0;
        std::size_t rays = 0;
        int screenshots = 0;
        int pickmaps = 0;
        int expectPassed = 0;
        int expectFailed = 0;
    };

    int Fail(int code, const std::string& message) {
        std::fprintf(stderr, "%s\n", message.c_str());
        return code;
    }

    std::string Place(const Script& script, const ScriptCommand& c) {
        return script.fileName + ":" + std::to_string(c.line) + ":" + std::to_string(c.column);
    }

}

int NCL::CSC8503::RunDemo(const DemoOptions& options) {
    const fs::path assets = options.assets.empty() ? fs::path(NCL_ASSET_DIR) : fs::path(options.assets);
    const std::string scriptPath = options.script.empty() ? (assets / "Scripts" / "demo.txt").string() : options.script;

    // The whole script is checked before anything else happens.
    ScriptParseOptions parseOptions;
    parseOptions.defaultWindowWidth = options.width;
    parseOptions.defaultWindowHeight = options.height;
    ScriptParseResult parsed = LoadScript(scriptPath, parseOptions);
    if (!parsed.Ok()) {
        return Fail(ExitBadUsage, parsed.ErrorText());
    }
    Script script = std::move(parsed.script);
    int width = script.windowWidth;
    int height = script.windowHeight;

    std::error_code ec;
    const fs::path outDir(options.outDir);
    fs::create_directories(outDir, ec);
    if (ec || !fs::is_directory(outDir)) {
        return Fail(ExitIOFailure, options.outDir + ": cannot create output folder: " +
                                       (ec ? ec.message() : std::string("not a directory")));
    }

    HeadlessContextResult context = CreateHeadlessContext(options.gl);
    if (!context.context) {
        return Fail(ExitBadEnvironment, context.status.Message());
    }
    std::printf("OpenGL: %s\n", context.context->Info().Describe().c_str());

    GameTechRendererOptions renderOptions;
    renderOptions.width = width;
    renderOptions.height = height;
    renderOptions.samples = options.msaa;
    renderOptions.assetDir = assets;
    std::unique_ptr<GameTechRenderer> renderer;
    if (Status s = GameTechRenderer::Create(*context.context, renderOptions, renderer); !s) {
        return Fail(ExitBadEnvironment, s.Message());
    }

    EventLog log;
    if (Status s = log.Open(outDir / "events.jsonl"); !s) {
        return Fail(ExitIOFailure, s.Message());
    }

    TutorialGame game;
    ScriptRunner runner(std::move(script));
    const Script& running = runner.GetScript();
    RunTotals totals;
    InputState input;
    ScriptFrame frame;
    Image image;
    while (runner.NextFrame(input, frame)) {
        for (const ScriptCommand* c : frame.before) {
            if (c->type == ScriptCommandType::Window && (c->width != width || c->height != height)) {
                width = c->width;
                height = c->height;
                if (Status s = renderer->Resize(width, height); !s) {
                    return Fail(ExitBadEnvironment, s.Message());
                }
            } else if (c->type == ScriptCommandType::Camera) {
                game.GetWorld().GetMainCamera().SetPosition(c->position).SetPitch(c->pitch).SetYaw(c->yaw);
            }
        }
        const Vector2 screen(static_cast<float>(width), static_cast<float>(height));
        game.UpdateGame(frame.dt, input, screen);
        for (const RayEvent& e : game.TakeRayEvents()) {
            ++totals.rays;
            if (Status s = log.Append(e); !s) {
                return Fail(ExitIOFailure, s.Message());
            }
        }
        bool drawn = false;  // draw only frames someone looks at; the pixels are the same
        for (const ScriptCommand* c : frame.after) {
            switch (c->type) {
                case ScriptCommandType::Screenshot:
                case ScriptCommandType::Pickmap: {
                    const bool pick = c->type == ScriptCommandType::Pickmap;
                    RenderFrameOptions frameOptions;
                    frameOptions.cursor = input.mouse.GetAbsolutePosition();
                    Status s = pick ? renderer->RenderPickMap(game.GetWorld(), image)
                                    : (drawn ? Status::Ok() : renderer->Render(game.GetWorld(), frameOptions));
                    if (s && !pick) {
                        drawn = true;
                        s = renderer->ReadPixels(image);
                    }
                    if (!s) {
                        return Fail(ExitBadEnvironment, Place(running, *c) + ": " + s.Message());
                    }
                    const fs::path file = outDir / c->name;
                    fs::create_directories(file.parent_path(), ec);
                    if (Status w = WritePNG(file, image); !w) {
                        return Fail(ExitIOFailure, Place(running, *c) + ": " + w.Message());
                    }
                    std::printf("wrote %s\n", file.string().c_str());
                    ++(pick ? totals.pickmaps : totals.screenshots);
                    break;
                }
                case ScriptCommandType::ExpectSelected:
                case ScriptCommandType::ExpectHit:
                case ScriptCommandType::ExpectDistance: {
                    std::string why;
                    if (CheckExpectation(*c, game, why)) {
                        ++totals.expectPassed;
                    } else {
                        ++totals.expectFailed;
                        std::fprintf(stderr, "%s: expectation failed: %s\n", Place(running, *c).c_str(), why.c_str());
                    }
                    break;
                }
                default:
                    break;
            }
        }
        Debug::UpdateRenderables(frame.dt);
        totals.frames = runner.FramesRun();
    }

    if (Status s = log.Close(); !s) {
        return Fail(ExitIOFailure, s.Message());
    }
    if (!options.dumpScene.empty()) {
        const std::string text = SceneToJson(game.GetWorld(), Vector2(float(width), float(height))).dump(2) + "\n";
        if (Status s = WriteFileAtomically(options.dumpScene, text.data(), text.size()); !s) {
            return Fail(ExitIOFailure, s.Message());
        }
        std::printf("wrote %s\n", options.dumpScene.c_str());
    }
    std::printf("frames %lld, rays %zu, screenshots %d, pickmaps %d, expectations %d passed, %d failed\n",
                static_cast<long long>(totals.frames), totals.rays, totals.screenshots, totals.pickmaps,
                totals.expectPassed, totals.expectFailed);
    return totals.expectFailed > 0 ? ExitExpectFailed : ExitSuccess;
}
