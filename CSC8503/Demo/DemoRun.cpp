// The demo's frame loop: script -> input -> TutorialGame -> rays, log, pictures, expectations.
#include "DemoRun.h"

#include "EventLog.h"
#include "Expectations.h"
#include "GameLoop.h"
#include "GameTechRenderer.h"
#include "HeadlessContext.h"
#include "OutputFolder.h"
#include "OutputPlan.h"
#include "PNGWriter.h"
#include "DemoScene.h"
#include "PictureChecks.h"
#include "ProgressLine.h"
#include "RunWriters.h"
#include "SceneJson.h"
#include <nlohmann/json.hpp>
#include "ScriptRunner.h"
#include "TutorialGame.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;
namespace fs = std::filesystem;

namespace {
    volatile std::sig_atomic_t stopSignal = 0;
    ProgressLine* progress = nullptr;  // the run's, cleared before any other line is printed

    void OnStopSignal(int sig) { stopSignal = sig; }

    // stdout that reports instead of killing: SIGPIPE is ignored, so a closed reader or a full
    // device shows up here as an errno, remembered once; the run goes on and ends with exit 4.
    int stdoutError = 0;
    void Say(const char* format, ...) {
        if (progress) progress->Clear();
        va_list args;
        va_start(args, format);
        const int n = std::vprintf(format, args);
        va_end(args);
        if ((n < 0 || std::fflush(stdout) != 0) && stdoutError == 0) {
            stdoutError = errno != 0 ? errno : EIO;
        }
    }

    struct RunTotals {
        std::int64_t frames = 0;
        std::size_t rays = 0;
        int screenshots = 0;
        int pickmaps = 0;
        int expectPassed = 0;
        int expectFailed = 0;
    };

    // A framebuffer that cannot be made: the size, the likely reasons and what to try.
    std::string FramebufferAdvice(const std::string& message, int width, int height, int samples) {
        if (message.find("framebuffer") == std::string::npos) {
            return message;
        }
        return message + "\n" + std::to_string(width) + "x" + std::to_string(height) + " with " + std::to_string(samples) +
               " samples could not be made: the GL driver may be out of memory, or the size may exceed its "
               "GL_MAX_RENDERBUFFER_SIZE; try a smaller --size (or window line)" +
               (samples > 1 ? std::string(" or --msaa 1") : std::string());
    }

    int Fail(int code, const std::string& message) {
        if (progress) progress->Clear();
        std::fprintf(stderr, "%s\n", message.c_str());
        return code;
    }

    std::string Place(const Script& script, const ScriptCommand& c) {
        return script.fileName + ":" + std::to_string(c.line) + ":" + std::to_string(c.column);
    }

    // Everything a run holds once it has started: set up by Start, advanced frame by frame.
    class DemoSession {
    public:
        explicit DemoSession(const DemoOptions& options)
            : options(options), writers(options), progressLine(::isatty(STDERR_FILENO) == 1) {
            progress = &progressLine;
        }
        ~DemoSession() { progress = nullptr; }
        DemoSession(const DemoSession&) = delete;
        DemoSession& operator=(const DemoSession&) = delete;

        // Parses the script, creates the output folder, the GL context, the renderer and the
        // log, in that order, so that a bad script fails before anything is written.
        // Returns -1 when ready, else the exit code.
        int Start();
        // Plays the whole script. Returns the exit code.
        int Play();
        // Stops after the current frame on SIGINT/SIGTERM: closes the log on a whole line, removes
        // temporaries, says what was written; returns 128 + the signal.
        int Stop(int sig);
        // Removes the output folder again when this run created it and fails before the first frame.
        void Abandon();

    private:
        // Applies the frame's window command; returns the frame's camera placement, if any.
        int ApplyBefore(const ScriptFrame& frame, std::optional<CameraPlacement>& camera);
        int Observe(const ScriptCommand& c, const InputState& input, bool& drawn);
        // The latest frame (drawn once per frame, with the cursor at the mouse) or the pick map
        // of the same view, read into `image`.
        Status Capture(bool pick, const InputState& input, bool& drawn);
        // Notes the frame's script lines and clicks in the run's record.
        void RecordFrame(const ScriptFrame& frame, const InputState& input);
        void RecordExpectation(const ScriptCommand& c, bool passed, const std::string& why,
                               std::chrono::steady_clock::time_point checkStart);
        // With --video: the frame drawn (if no observer drew it) and encoded.
        int EncodeFrame(const ScriptFrame& frame, const InputState& input, bool& drawn);
        int Finish();

        const DemoOptions& options;
        fs::path assets;
        std::unique_ptr<OutputFolder> out;
        std::unique_ptr<OutputFolder> dumpFolder;  // the --dump-scene folder when it is not --out
        SceneDumpTarget dumpTarget;
        bool createdOut = false;
        std::unique_ptr<ScriptRunner> runner;
        std::unique_ptr<HeadlessContext> context;
        std::unique_ptr<GameTechRenderer> renderer;
        EventLog log;
        std::shared_ptr<const SceneDescription> scene;
        std::unique_ptr<TutorialGame> game;
        std::unique_ptr<GameLoop> loop;
        RunTotals totals;
        RunWriters writers;
        ProgressLine progressLine;
        std::vector<Vector2> frameClicks;  // the clicks of the current frame
        std::int64_t frameIndex = 0;
        bool imageIsFrame = false;         // `image` holds the current frame's picture
        std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
        Image image;
        int width = 0;
        int height = 0;
    };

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
        std::fprintf(stderr,
                     "stopped by %s after frame %lld: wrote %s (%zu whole lines), %d screenshots, %d pickmaps%s\n", name,
                     static_cast<long long>(totals.frames), out ? out->Display(EventLogName).c_str() : EventLogName,
                     log.LinesWritten(), totals.screenshots, totals.pickmaps,
                     options.dumpScene.empty() && writers.Planned().empty() ? ""
                     : "; no scene dump, report, JUnit file or video");
        if (!closed) {
            std::fprintf(stderr, "%s\n", closed.Message().c_str());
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

    void DemoSession::RecordFrame(const ScriptFrame& frame, const InputState& input) {
        RunRecord& record = writers.Record();
        frameIndex = frame.index;
        frameClicks.clear();
        if (frame.source) {
            record.LineRan(frame.source->line, frame.index);
            if (frame.source->type == ScriptCommandType::Click && input.mouse.ButtonDown(frame.source->button)) {
                frameClicks.push_back(input.mouse.GetAbsolutePosition());
            }
        }
        for (const ScriptCommand* c : frame.before) record.LineRan(c->line, frame.index);
        for (const ScriptCommand* c : frame.after) record.LineRan(c->line, frame.index);
    }

    int DemoSession::EncodeFrame(const ScriptFrame& frame, const InputState& input, bool& drawn) {
        if (!writers.WantsEveryFrame()) {
            return -1;
        }
        if (!imageIsFrame) {
            if (Status s = Capture(false, input, drawn); !s) {
                return Fail(ExitBadEnvironment, "--video: frame " + std::to_string(frame.index) + ": " + s.Message());
            }
        }
        if (Status s = writers.AddFrame(image); !s) {
            return Fail(ExitIOFailure, "--video: " + s.Message());
        }
        return -1;
    }

    Status DemoSession::Capture(bool pick, const InputState& input, bool& drawn) {
        imageIsFrame = false;
        if (pick) {
            return renderer->RenderPickMap(game->GetWorld(), image);
        }
        RenderFrameOptions frameOptions;
        frameOptions.cursor = input.mouse.GetAbsolutePosition();
        Status s = drawn ? Status::Ok() : renderer->Render(game->GetWorld(), frameOptions);
        drawn = drawn || s.IsOk();
        if (s) {
            s = renderer->ReadPixels(image);
            imageIsFrame = s.IsOk();
        }
        return s;
    }

    int DemoSession::Observe(const ScriptCommand& c, const InputState& input, bool& drawn) {
        const Script& script = runner->GetScript();
        switch (c.type) {
            case ScriptCommandType::Screenshot:
            case ScriptCommandType::Pickmap: {
                const bool pick = c.type == ScriptCommandType::Pickmap;
                Status s = Capture(pick, input, drawn);
                if (!s) {
                    return Fail(ExitBadEnvironment, Place(script, c) + ": " + s.Message());
                }
                if (Status w = WritePNG(*out, c.name, image); !w) {
                    return Fail(ExitIOFailure, Place(script, c) + ": " + w.Message());
                }
                Say("wrote %s\n", out->Display(c.name).c_str());
                ++(pick ? totals.pickmaps : totals.screenshots);
                writers.Record().captures.push_back({c.name, pick, c.line, frameIndex, frameClicks});
                return -1;
            }
            case ScriptCommandType::ExpectImage:
            case ScriptCommandType::ExpectPick: {
                const auto checkStart = std::chrono::steady_clock::now();
                const bool pick = c.type == ScriptCommandType::ExpectPick;
                Status s = Capture(pick, input, drawn);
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
                    if (Status w = WritePNG(*out, name, picture); !w) {
                        return Fail(ExitIOFailure, Place(script, c) + ": " + w.Message());
                    }
                }
                ++(r.passed ? totals.expectPassed : totals.expectFailed);
                RecordExpectation(c, r.passed, r.why, checkStart);
                if (!r.passed) {
                    for (const auto& picture : r.pictures) {
                        writers.Record().expectations.back().pictures.push_back(picture.first);
                    }
                    std::fprintf(stderr, "%s: expectation failed: %s\n", Place(script, c).c_str(), r.why.c_str());
                    for (const auto& picture : r.pictures) {
                        std::fprintf(stderr, "  wrote %s\n", out->Display(picture.first).c_str());
                    }
                } else if (options.updateGoldens && !pick) {
                    Say("%s\n", r.why.c_str());
                }
                return -1;
            }
            case ScriptCommandType::ExpectSees:
            case ScriptCommandType::ExpectSelected:
            case ScriptCommandType::ExpectHit:
            case ScriptCommandType::ExpectDistance: {
                std::string why;
                const auto checkStart = std::chrono::steady_clock::now();
                const bool passed = CheckExpectation(c, *game, why);
                RecordExpectation(c, passed, why, checkStart);
                if (passed) {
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

    void DemoSession::RecordExpectation(const ScriptCommand& c, bool passed, const std::string& why,
                                        std::chrono::steady_clock::time_point checkStart) {
        RunRecord& record = writers.Record();
        RecordedExpectation e;
        e.line = c.line;
        e.column = c.column;
        if (c.line >= 1 && static_cast<std::size_t>(c.line) <= record.scriptLines.size()) {
            std::string text = record.scriptLines[c.line - 1];
            text = text.substr(0, text.find('#'));
            const std::size_t first = text.find_first_not_of(" \t");
            e.text = first == std::string::npos ? "" : text.substr(first, text.find_last_not_of(" \t") - first + 1);
        }
        e.frame = frameIndex;
        e.passed = passed;
        e.why = why;
        e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - checkStart).count();
        record.expectations.push_back(std::move(e));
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
}

int NCL::CSC8503::RunDemo(const DemoOptions& options) {
    std::fflush(stdout);
    std::clearerr(stdout);
    stdoutError = options.stdoutClosed ? EBADF : 0;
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
    if (stdoutError != 0) {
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
