// The demo's frame loop: script -> input -> TutorialGame -> rays, log, pictures, expectations.
#include "DemoRun.h"

#include "EventLog.h"
#include "Expectations.h"
#include "GameLoop.h"
#include "GameTechRenderer.h"
#include "HeadlessContext.h"
#include "AtomicFile.h"
#include "PNGWriter.h"
#include "DemoScene.h"
#include "PictureChecks.h"
#include "SceneJson.h"
#include <nlohmann/json.hpp>
#include "ScriptRunner.h"
#include "TutorialGame.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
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

    // Everything a run holds once it has started: set up by Start, advanced frame by frame.
    class DemoSession {
    public:
        explicit DemoSession(const DemoOptions& options) : options(options) {}

        // Parses the script, creates the output folder, the GL context, the renderer and the
        // log, in that order, so that a bad script fails before anything is written.
        // Returns -1 when ready, else the exit code.
        int Start();
        // Plays the whole script. Returns the exit code.
        int Play();

    private:
        // Applies the frame's window command; returns the frame's camera placement, if any.
        int ApplyBefore(const ScriptFrame& frame, std::optional<CameraPlacement>& camera);
        int Observe(const ScriptCommand& c, const InputState& input, bool& drawn);
        int Finish();

        const DemoOptions& options;
        fs::path assets;
        fs::path outDir;
        std::unique_ptr<ScriptRunner> runner;
        std::unique_ptr<HeadlessContext> context;
        std::unique_ptr<GameTechRenderer> renderer;
        EventLog log;
        std::shared_ptr<const SceneDescription> scene;
        std::unique_ptr<TutorialGame> game;
        std::unique_ptr<GameLoop> loop;
        RunTotals totals;
        Image image;
        int width = 0;
        int height = 0;
    };

    int DemoSession::Start() {
        assets = options.assets.empty() ? fs::path(NCL_ASSET_DIR) : fs::path(options.assets);
        if (std::error_code dirError; !fs::is_directory(assets, dirError)) {
            return Fail(ExitBadEnvironment, assets.string() + ": asset folder not found");
        }
        const std::string scriptPath =
            options.script.empty() ? (assets / "Scripts" / "demo.txt").string() : options.script;

        ScriptParseOptions parseOptions;
        parseOptions.defaultWindowWidth = options.width;
        parseOptions.defaultWindowHeight = options.height;
        ScriptParseResult parsed = LoadScript(scriptPath, parseOptions);
        if (!parsed.Ok()) {
            return Fail(ExitBadUsage, parsed.ErrorText());
        }
        width = parsed.script.windowWidth;
        height = parsed.script.windowHeight;
        runner = std::make_unique<ScriptRunner>(std::move(parsed.script));
        if (const int code = LoadDemoScene(options, assets, scene); code >= 0) {
            return code;   // before any output: a bad scene writes nothing
        }

        std::error_code ec;
        outDir = options.outDir;
        fs::create_directories(outDir, ec);
        if (ec || !fs::is_directory(outDir)) {
            return Fail(ExitIOFailure, options.outDir + ": cannot create output folder: " +
                                           (ec ? ec.message() : std::string("not a directory")));
        }

        HeadlessContextResult created = CreateHeadlessContext(options.gl);
        if (!created.context) {
            return Fail(ExitBadEnvironment, created.status.Message());
        }
        context = std::move(created.context);
        std::printf("OpenGL: %s\n", context->Info().Describe().c_str());

        GameTechRendererOptions renderOptions;
        renderOptions.width = width;
        renderOptions.height = height;
        renderOptions.samples = options.msaa;
        renderOptions.assetDir = assets;
        renderOptions.floorLayer = GameLayer::Floor;
        if (Status s = GameTechRenderer::Create(*context, renderOptions, renderer); !s) {
            return Fail(ExitBadEnvironment, s.Message());
        }
        game = std::make_unique<TutorialGame>(scene);
        if (!game->MissingAssets().empty()) {
            return Fail(ExitBadEnvironment, game->MissingAssets());
        }
        if (Status s = log.Open(outDir / "events.jsonl"); !s) {
            return Fail(ExitIOFailure, s.Message());
        }
        loop = std::make_unique<GameLoop>(*game, Vector2(static_cast<float>(width), static_cast<float>(height)));
        return -1;
    }

    int DemoSession::Play() {
        InputState input;
        ScriptFrame frame;
        while (runner->NextFrame(input, frame)) {
            std::optional<CameraPlacement> camera;
            if (const int code = ApplyBefore(frame, camera); code >= 0) {
                return code;
            }
            for (const RayEvent& e : loop->Step(frame.dt, input, camera)) {
                ++totals.rays;
                if (Status s = log.Append(e); !s) {
                    return Fail(ExitIOFailure, s.Message());
                }
            }
            bool drawn = false;  // only frames someone looks at are drawn; the pixels are the same
            for (const ScriptCommand* c : frame.after) {
                if (const int code = Observe(*c, input, drawn); code >= 0) {
                    return code;
                }
            }
            totals.frames = runner->FramesRun();
        }
        return Finish();
    }

    int DemoSession::ApplyBefore(const ScriptFrame& frame, std::optional<CameraPlacement>& camera) {
        for (const ScriptCommand* c : frame.before) {
            if (c->type == ScriptCommandType::Window && (c->width != width || c->height != height)) {
                width = c->width;
                height = c->height;
                if (Status s = renderer->Resize(width, height); !s) {
                    return Fail(ExitBadEnvironment, s.Message());
                }
                loop->SetScreenSize(Vector2(static_cast<float>(width), static_cast<float>(height)));
            } else if (c->type == ScriptCommandType::Camera) {
                camera = CameraPlacement{c->position, c->pitch, c->yaw};
            }
        }
        return -1;
    }

    int DemoSession::Observe(const ScriptCommand& c, const InputState& input, bool& drawn) {
        const Script& script = runner->GetScript();
        switch (c.type) {
            case ScriptCommandType::Screenshot:
            case ScriptCommandType::Pickmap: {
                const bool pick = c.type == ScriptCommandType::Pickmap;
                Status s;
                if (pick) {
                    s = renderer->RenderPickMap(game->GetWorld(), image);
                } else {
                    RenderFrameOptions frameOptions;
                    frameOptions.cursor = input.mouse.GetAbsolutePosition();
                    s = drawn ? Status::Ok() : renderer->Render(game->GetWorld(), frameOptions);
                    drawn = drawn || s.IsOk();
                    if (s) {
                        s = renderer->ReadPixels(image);
                    }
                }
                if (!s) {
                    return Fail(ExitBadEnvironment, Place(script, c) + ": " + s.Message());
                }
                const fs::path file = outDir / c.name;
                std::error_code ec;
                fs::create_directories(file.parent_path(), ec);
                if (Status w = WritePNG(file, image); !w) {
                    return Fail(ExitIOFailure, Place(script, c) + ": " + w.Message());
                }
                std::printf("wrote %s\n", file.string().c_str());
                ++(pick ? totals.pickmaps : totals.screenshots);
                return -1;
            }
            case ScriptCommandType::ExpectImage:
            case ScriptCommandType::ExpectPick: {
                const bool pick = c.type == ScriptCommandType::ExpectPick;
                Status s;
                if (pick) {
                    s = renderer->RenderPickMap(game->GetWorld(), image);
                } else {
                    RenderFrameOptions frameOptions;
                    frameOptions.cursor = input.mouse.GetAbsolutePosition();
                    s = drawn ? Status::Ok() : renderer->Render(game->GetWorld(), frameOptions);
                    drawn = drawn || s.IsOk();
                    s = s ? renderer->ReadPixels(image) : s;
                }
                if (!s) {
                    return Fail(ExitBadEnvironment, Place(script, c) + ": " + s.Message());
                }
                const PictureCheck r = pick ? CheckPickExpectation(c, image, game->GetWorld())
                                            : CheckImageExpectation(c, script.fileName, image,
                                                                    context->Info().renderer, options.updateGoldens);
                if (!r.error.empty()) {
                    return Fail(ExitIOFailure, Place(script, c) + ": " + r.error);
                }
                for (const auto& [name, picture] : r.pictures) {
                    if (Status w = WritePNG(outDir / name, picture); !w) {
                        return Fail(ExitIOFailure, Place(script, c) + ": " + w.Message());
                    }
                }
                ++(r.passed ? totals.expectPassed : totals.expectFailed);
                if (!r.passed) {
                    std::fprintf(stderr, "%s: expectation failed: %s\n", Place(script, c).c_str(), r.why.c_str());
                    for (const auto& picture : r.pictures) {
                        std::fprintf(stderr, "  wrote %s\n", (outDir / picture.first).string().c_str());
                    }
                } else if (options.updateGoldens && !pick) {
                    std::printf("%s\n", r.why.c_str());
                }
                return -1;
            }
            case ScriptCommandType::ExpectSees:
            case ScriptCommandType::ExpectSelected:
            case ScriptCommandType::ExpectHit:
            case ScriptCommandType::ExpectDistance: {
                std::string why;
                if (CheckExpectation(c, *game, why)) {
                    ++totals.expectPassed;
                } else {
                    ++totals.expectFailed;
                    std::fprintf(stderr, "%s: expectation failed: %s\n", Place(script, c).c_str(), why.c_str());
                }
                return -1;
            }
            default:
                return -1;
        }
    }

    int DemoSession::Finish() {
        if (Status s = log.Close(); !s) {
            return Fail(ExitIOFailure, s.Message());
        }
        if (!options.dumpScene.empty()) {
            const Vector2 viewport(static_cast<float>(width), static_cast<float>(height));
            const std::string text = DemoSceneDump(*game, viewport, options.dumpScene);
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
}

int NCL::CSC8503::RunDemo(const DemoOptions& options) {
    DemoSession session(options);
    if (const int code = session.Start(); code >= 0) {
        return code;
    }
    return session.Play();
}
