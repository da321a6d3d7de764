// The demo's frame loop: script -> input -> TutorialGame -> rays, log, pictures, expectations.
#include "DemoRun.h"

#include "DemoSession.h"
#include "SceneJson.h"

#include <sys/stat.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;
namespace fs = std::filesystem;

namespace {
    volatile std::sig_atomic_t stopSignal = 0;

    void OnStopSignal(int sig) { stopSignal = sig; }
}

std::string NCL::CSC8503::FramebufferAdvice(const std::string& message, int width, int height, int samples) {
    if (message.find("framebuffer") == std::string::npos) {
        return message;
    }
    return message + "\n" + std::to_string(width) + "x" + std::to_string(height) + " with " + std::to_string(samples) +
           " samples could not be made: the GL driver may be out of memory, or the size may exceed its "
           "GL_MAX_RENDERBUFFER_SIZE; try a smaller --size (or window line)" +
           (samples > 1 ? std::string(" or --msaa 1") : std::string());
}

int DemoSession::Start() {
    // The script first: a bad or unreadable script fails before assets or outputs are looked
    // at (an unprivileged run that cannot see the asset folder still gets the script's reason).
    const fs::path compiledAssets = options.assets.empty() ? fs::path(NCL_ASSET_DIR) : fs::path(options.assets);
    const std::string scriptPath =
        options.script.empty() ? (compiledAssets / "Scripts" / "demo.txt").string() : options.script;

    ScriptParseOptions parseOptions;
    parseOptions.defaultWindowWidth = options.width;
    parseOptions.defaultWindowHeight = options.height;
    ScriptParseResult parsed = LoadScript(scriptPath, parseOptions);
    if (!parsed.Ok()) {
        assets = compiledAssets;
        if (std::error_code dirError; options.script.empty() && !fs::is_directory(assets, dirError)) {
            return Fail(ExitBadEnvironment, assets.string() + ": asset folder not found");
        }
        return Fail(ExitBadUsage, parsed.ErrorText());
    }
    writers.Record().SetScript(scriptPath, parsed.script.source);
    writers.Record().timestamp = UtcTimestamp();
    const std::vector<RunOutput> runOutputs = writers.Planned();
    if (const std::string plan = CheckScriptPlan(parsed.script, runOutputs); !plan.empty()) {
        std::fprintf(stderr, "%s", plan.c_str());
        return ExitBadUsage;
    }
    if (!options.dumpScene.empty()) {
        if (const std::string why = ResolveSceneDump(options.dumpScene, options.outDir, parsed.script, dumpTarget, runOutputs);
            !why.empty()) {
            return Fail(ExitBadUsage, why);
        }
    }
    assets = compiledAssets;
    if (std::error_code dirError; !fs::is_directory(assets, dirError)) {
        return Fail(ExitBadEnvironment, assets.string() + ": asset folder not found");
    }
    if (const int code = LoadDemoScene(options, assets, scene); code >= 0) {
        return code;   // before any output: a bad scene writes nothing
    }
    width = parsed.script.windowWidth;
    height = parsed.script.windowHeight;
    if (const int code = writers.CheckVideo(width, height); code >= 0) {
        return code;   // before any output: a video that cannot be made writes nothing
    }
    runner = std::make_unique<ScriptRunner>(std::move(parsed.script));
    const Script& script = runner->GetScript();

    std::error_code existsError;
    createdOut = !fs::exists(fs::symlink_status(options.outDir, existsError));
    if (Status s = OutputFolder::Open(options.outDir, true, out); !s) {
        return Fail(ExitIOFailure, s.Message());
    }
    if (Status s = out->Lock(); !s) {
        createdOut = false;  // another run's folder
        return Fail(ExitIOFailure, s.Message());
    }
    out->RemoveStaleTemporaries();
    if (const std::string plan = CheckFolderPlan(script, *out, runOutputs); !plan.empty()) {
        std::fprintf(stderr, "%s", plan.c_str());
        return ExitIOFailure;
    }
    if (!options.dumpScene.empty() && !dumpTarget.inOutFolder) {
        if (Status s = OutputFolder::Open(dumpTarget.folder, false, dumpFolder); !s) {
            return Fail(ExitIOFailure, "--dump-scene: " + s.Message());
        }
        if (const std::string why = dumpFolder->CheckName(dumpTarget.name); !why.empty()) {
            return Fail(ExitBadUsage, "--dump-scene: '" + options.dumpScene + "' " + why);
        }
    }

    if (options.noShaderCache) {
        ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);  // read by Mesa when the context is made
    }
    HeadlessContextResult created = CreateHeadlessContext(options.gl);
    if (!created.context) {
        return Fail(ExitBadEnvironment, created.status.Message());
    }
    context = std::move(created.context);
    Say("OpenGL: %s\n", context->Info().Describe().c_str());

    GameTechRendererOptions renderOptions;
    renderOptions.width = width;
    renderOptions.height = height;
    renderOptions.samples = options.msaa;
    renderOptions.assetDir = assets;
    renderOptions.floorLayer = GameLayer::Floor;
    if (Status s = GameTechRenderer::Create(*context, renderOptions, renderer); !s) {
        return Fail(ExitBadEnvironment, FramebufferAdvice(s.Message(), width, height, options.msaa));
    }
    game = std::make_unique<TutorialGame>(scene);
    if (!game->MissingAssets().empty()) {
        return Fail(ExitBadEnvironment, game->MissingAssets());
    }
    if (const int code = writers.OpenVideo(*out, width, height); code >= 0) {
        return code;
    }
    RunRecord& record = writers.Record();
    record.backend = context->Info().Describe();
    record.width = width;
    record.height = height;
    record.msaa = options.msaa;
    if (Status s = log.Open(*out, EventLogName); !s) {
        return Fail(ExitIOFailure, s.Message());
    }
    createdOut = false;  // from here on the folder holds this run's output
    loop = std::make_unique<GameLoop>(*game, Vector2(static_cast<float>(width), static_cast<float>(height)));
    return -1;
}

void DemoSession::Abandon() {
    if (out && createdOut) {
        const fs::path path = out->Path();
        out.reset();  // releases and removes the lock file
        std::error_code ignored;
        fs::remove(path, ignored);  // only an empty folder goes
    }
}

int DemoSession::Stop(int sig) {
    const Status closed = log.Close();
    if (out) {
        out->RemoveStaleTemporaries();
    }
    const char* name = sig == SIGINT ? "SIGINT" : "SIGTERM";
    SayError(
                 "stopped by %s after frame %lld: wrote %s (%zu whole lines), %d screenshots, %d pickmaps%s\n", name,
                 static_cast<long long>(totals.frames), out ? out->Display(EventLogName).c_str() : EventLogName,
                 log.LinesWritten(), totals.screenshots, totals.pickmaps,
                 options.dumpScene.empty() && writers.Planned().empty() ? ""
                 : "; no scene dump, report, JUnit file or video");
    if (!closed) {
        SayError("%s\n", closed.Message().c_str());
    }
    Say("frames %lld, rays %zu, screenshots %d, pickmaps %d, stopped by %s\n", static_cast<long long>(totals.frames),
        totals.rays, totals.screenshots, totals.pickmaps, name);
    return 128 + sig;
}

int DemoSession::Play() {
    InputState input;
    ScriptFrame frame;
    while (runner->NextFrame(input, frame)) {
        if (stopSignal != 0) {
            return Stop(stopSignal);
        }
        std::optional<CameraPlacement> camera;
        if (const int code = ApplyBefore(frame, camera); code >= 0) {
            return code;
        }
        RecordFrame(frame, input);
        const std::vector<RayEvent>& events = loop->Step(frame.dt, input, camera);
        if (!events.empty()) {
            if (Status s = out->CheckStillThere(); !s) {
                return Fail(ExitIOFailure, out->Display(EventLogName) + ": not written: " + s.Message());
            }
        }
        for (const RayEvent& e : events) {
            ++totals.rays;
            if (Status s = log.Append(e); !s) {
                return Fail(ExitIOFailure, s.Message());
            }
            if (options.report) {
                // Only the report lists them (memory stays flat otherwise), by the script's frame.
                writers.Record().rays.push_back(e);
                writers.Record().rays.back().frame = static_cast<int>(frame.index);
            }
        }
        bool drawn = false;  // only frames someone looks at are drawn; the pixels are the same
        imageIsFrame = false;
        for (const ScriptCommand* c : frame.after) {
            if (const int code = Observe(*c, input, drawn); code >= 0) {
                return code;
            }
        }
        if (const int code = EncodeFrame(frame, input, drawn); code >= 0) {
            return code;
        }
        totals.frames = runner->FramesRun();
        progressLine.Update(totals.frames, runner->TotalFrames());
    }
    if (stopSignal != 0) {
        return Stop(stopSignal);
    }
    return Finish();
}

int DemoSession::ApplyBefore(const ScriptFrame& frame, std::optional<CameraPlacement>& camera) {
    for (const ScriptCommand* c : frame.before) {
        if (c->type == ScriptCommandType::Window && (c->width != width || c->height != height)) {
            width = c->width;
            height = c->height;
            if (Status s = renderer->Resize(width, height); !s) {
                return Fail(ExitBadEnvironment, FramebufferAdvice(s.Message(), width, height, options.msaa));
            }
            loop->SetScreenSize(Vector2(static_cast<float>(width), static_cast<float>(height)));
        } else if (c->type == ScriptCommandType::Camera) {
            camera = CameraPlacement{c->position, c->pitch, c->yaw};
        }
    }
    return -1;
}

int DemoSession::Finish() {
    if (Status s = log.Close(); !s) {
        return Fail(ExitIOFailure, s.Message());
    }
    RunRecord& record = writers.Record();
    record.frames = totals.frames;
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::vector<std::string> written;
    if (Status s = writers.Finish(*out, written); !s) {
        return Fail(ExitIOFailure, s.Message());
    }
    for (const std::string& name : written) {
        Say("wrote %s\n", out->Display(name).c_str());
    }
    if (!options.dumpScene.empty()) {
        const Vector2 viewport(static_cast<float>(width), static_cast<float>(height));
        const std::string text = DemoSceneDump(*game, viewport, options.dumpScene);
        OutputFolder& folder = dumpTarget.inOutFolder ? *out : *dumpFolder;
        if (Status s = folder.WriteFile(dumpTarget.name, text.data(), text.size()); !s) {
            return Fail(ExitIOFailure, "--dump-scene: " + s.Message());
        }
        Say("wrote %s\n", options.dumpScene.c_str());
    }
    Say("frames %lld, rays %zu, screenshots %d, pickmaps %d, expectations %d passed, %d failed\n",
                static_cast<long long>(totals.frames), totals.rays, totals.screenshots, totals.pickmaps,
                totals.expectPassed, totals.expectFailed);
    if (options.report) {
        Say("report: %s\n", out->Display(ReportName).c_str());
    }
    return totals.expectFailed > 0 ? ExitExpectFailed : ExitSuccess;
}

int NCL::CSC8503::RunDemo(const DemoOptions& options) {
    std::fflush(stdout);
    std::clearerr(stdout);
    ResetStdoutError(options.stdoutClosed ? EBADF : 0);
    int code = -1;
    {
        DemoSession session(options);
        code = session.Start();
        if (code >= 0) {
            session.Abandon();
        } else {
            code = session.Play();
        }
    }
    if (const int stdoutError = StdoutError(); stdoutError != 0) {
        std::fprintf(stderr, "stdout: cannot write: %s%s\n", std::strerror(stdoutError),
                     options.stdoutClosed ? " (stdout was closed when the run started)"
                                          : "; the run went on and every output was still written");
        if (code == ExitSuccess || code == ExitExpectFailed) {
            code = ExitIOFailure;
        }
    }
    return code;
}

void NCL::CSC8503::InstallDemoSignalHandlers() {
    struct sigaction stop {};
    stop.sa_handler = OnStopSignal;
    sigemptyset(&stop.sa_mask);
    stop.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &stop, nullptr);
    ::sigaction(SIGTERM, &stop, nullptr);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    ::sigaction(SIGPIPE, &ignore, nullptr);
    ::sigaction(SIGXFSZ, &ignore, nullptr);
}
