// Setting a run up: the script, the output plan, the scene, the GL context, the renderer, the log.
#include "DemoSession.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;
namespace fs = std::filesystem;

std::string NCL::CSC8503::FramebufferAdvice(const std::string& message, int width, int height, int samples) {
    if (message.find("framebuffer") == std::string::npos) {
        return message;
    }
    return message + "\n" + std::to_string(width) + "x" + std::to_string(height) + " with " + std::to_string(samples) +
           " samples could not be made: the GL driver may be out of memory, or the size may exceed its "
           "GL_MAX_RENDERBUFFER_SIZE; try a smaller --size (or window line)" +
           (samples > 1 ? std::string(" or --msaa 1") : std::string());
}

std::optional<ExitCode> DemoSession::Start() {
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
            return Fail(ExitCode::BadEnvironment, assets.string() + ": asset folder not found");
        }
        return Fail(ExitCode::BadUsage, parsed.ErrorText());
    }
    if (const auto stopped = StoppedBeforeFirstFrame()) {
        return stopped;
    }
    writers.Record().SetScript(scriptPath, parsed.script.source);
    writers.Record().timestamp = UtcTimestamp();
    const std::vector<RunOutput> runOutputs = writers.Planned();
    if (const std::string plan = CheckScriptPlan(parsed.script, runOutputs); !plan.empty()) {
        SayError("%s", plan.c_str());
        return ExitCode::BadUsage;
    }
    pictureStems = FailurePictureStems(parsed.script, runOutputs);
    if (!options.dumpScene.empty()) {
        if (const std::string why = ResolveSceneDump(options.dumpScene, options.outDir, parsed.script, dumpTarget, runOutputs);
            !why.empty()) {
            return Fail(ExitCode::BadUsage, why);
        }
    }
    assets = compiledAssets;
    if (std::error_code dirError; !fs::is_directory(assets, dirError)) {
        return Fail(ExitCode::BadEnvironment, assets.string() + ": asset folder not found");
    }
    if (const auto code = LoadDemoScene(options, assets, scene, StoppedBeforeFirstFrame)) {
        return code;   // before any output: a bad scene writes nothing
    }
    if (!options.dumpScene.empty()) {
        if (const std::string why = SceneDumpProblem(*scene, options.dumpScene); !why.empty()) {
            return Fail(ExitCode::BadUsage, why);
        }
    }
    if (const auto stopped = StoppedBeforeFirstFrame()) {
        return stopped;
    }
    width = parsed.script.windowWidth;
    height = parsed.script.windowHeight;
    if (const auto code = writers.CheckVideo(width, height)) {
        return code;   // before any output: a video that cannot be made writes nothing
    }
    runner = std::make_unique<ScriptRunner>(std::move(parsed.script));
    const Script& script = runner->GetScript();
    // The script runs at 60 frames a second of game time.
    videoHolds = !options.video.empty() &&
                 (options.videoPace == "hold" ||
                  (options.videoPace == "auto" && static_cast<double>(runner->TotalFrames()) < VideoShortSeconds * 60.0));

    std::error_code existsError;
    createdOut = !fs::exists(fs::symlink_status(options.outDir, existsError));
    if (Status s = OutputFolder::Open(options.outDir, true, out); !s) {
        return Fail(ExitCode::IOFailure, s.Message());
    }
    if (Status s = out->Lock(); !s) {
        createdOut = false;  // another run's folder
        return Fail(ExitCode::IOFailure, s.Message());
    }
    out->RemoveStaleTemporaries();
    if (const std::string plan = CheckFolderPlan(script, *out, runOutputs); !plan.empty()) {
        SayError("%s", plan.c_str());
        return ExitCode::IOFailure;
    }
    if (!options.dumpScene.empty() && !dumpTarget.inOutFolder) {
        if (Status s = OutputFolder::Open(dumpTarget.folder, false, dumpFolder); !s) {
            return Fail(ExitCode::IOFailure, "--dump-scene: " + s.Message());
        }
        if (const std::string why = dumpFolder->CheckName(dumpTarget.name); !why.empty()) {
            return Fail(ExitCode::BadUsage, "--dump-scene: '" + options.dumpScene + "' " + why);
        }
    }

    if (options.noShaderCache) {
        ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);  // read by Mesa when the context is made
    }
    HeadlessContextResult created = CreateHeadlessContext(options.gl);
    if (!created.context) {
        return Fail(ExitCode::BadEnvironment, created.status.Message());
    }
    context = std::move(created.context);
    Say("OpenGL: %s\n", context->Info().Describe().c_str());

    GameTechRendererOptions renderOptions;
    renderOptions.width = width;
    renderOptions.height = height;
    renderOptions.samples = options.msaa;
    std::string msaaNote;
    if (!options.msaaGiven) {  // the default: the most samples the driver has, up to 4
        GLint most = 1;
        context->GL().glGetIntegerv(GL_MAX_SAMPLES, &most);
        if (most < renderOptions.samples) {
            renderOptions.samples = std::max(1, static_cast<int>(most));
            const std::string wanted = std::to_string(options.msaa);
            msaaNote = "the GL driver's GL_MAX_SAMPLES is " + std::to_string(most) + ": drawing with " +
                       (renderOptions.samples == 1 ? std::string("no multisampling")
                                                   : std::to_string(renderOptions.samples) + "x MSAA") +
                       ", not the default " + wanted + "x (--msaa " + wanted + " would fail)";
            Say("MSAA: %s\n", msaaNote.c_str());
        }
    }
    renderOptions.assetDir = assets;
    renderOptions.floorLayer = GameLayer::Floor;
    if (Status s = GameTechRenderer::Create(*context, renderOptions, renderer); !s) {
        return Fail(ExitCode::BadEnvironment, FramebufferAdvice(s.Message(), width, height, renderOptions.samples));
    }
    if (const auto stopped = StoppedBeforeFirstFrame()) {
        return stopped;   // after the GL context, the slowest step; Abandon removes a new --out
    }
    game = std::make_unique<TutorialGame>(scene);
    if (!game->MissingAssets().empty()) {
        return Fail(ExitCode::BadEnvironment, game->MissingAssets());
    }
    if (const auto code = writers.OpenVideo(*out, width, height)) {
        return code;
    }
    RunRecord& record = writers.Record();
    record.backend = context->Info().Describe();
    record.width = width;
    record.height = height;
    record.msaa = renderOptions.samples;
    record.msaaNote = msaaNote;
    if (Status s = log.Open(*out, EventLogName); !s) {
        return Fail(ExitCode::IOFailure, s.Message());
    }
    createdOut = false;  // from here on the folder holds this run's output
    loop = std::make_unique<GameLoop>(*game, Vector2(static_cast<float>(width), static_cast<float>(height)));
    return std::nullopt;
}

void DemoSession::Abandon() {
    if (out && createdOut) {
        const fs::path path = out->Path();
        out.reset();  // releases and removes the lock file
        std::error_code ignored;
        fs::remove(path, ignored);  // only an empty folder goes
    }
}
