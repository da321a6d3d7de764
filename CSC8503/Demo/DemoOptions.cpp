#include "DemoOptions.h"

#include "DemoMessages.h"
#include "ScriptOutputNames.h"
#include "VideoFormat.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <regex>

using namespace NCL::CSC8503;

std::optional<ExitCode> NCL::CSC8503::ParseDemoOptions(int argc, char** argv, DemoOptions& out) {
    CLI::App app{"Runs the CSC8503 raycasting demo on a script of input and writes PNGs and an event log."};
    app.footer("Exit codes: 0 success; 1 an expect line failed; 2 bad usage or bad script; "
               "3 no GL backend, assets missing/broken or no video encoder; 4 an output could not be written (or the output "
               "folder is in use by another run); 130/143 stopped by SIGINT/SIGTERM after a frame.\n"
               "Environment: NCL_GL replaces --gl auto (the MUJOCO_GL convention).");
    std::string size;
    std::string msaa = "4";
    CLI::Option* script = app.add_option("script", out.script, "Script of input (default: Assets/Scripts/demo.txt)");
    app.add_option("--out", out.outDir, "Output folder for PNGs, events.jsonl (created if missing)")
        ->capture_default_str();
    app.add_option("--gl", out.gl, "OpenGL backend")
        ->check(CLI::IsMember({"auto", "egl-device", "egl-surfaceless", "osmesa"}))
        ->capture_default_str();
    app.add_option("--size", size, "Window size WxH in pixels (a script's window line wins), default 1280x720");
    app.add_option("--dump-scene", out.dumpScene, "Write the world (camera and objects) as JSON to FILE after the run");
    app.add_option("--scene", out.scene, "World to load (JSON, the --dump-scene format; default: Assets/Scenes/default.json)");
    app.add_flag("--update-goldens", out.updateGoldens, "expect image writes the frame as its golden instead of comparing (refused under CI=true)");
    app.add_option("--assets", out.assets, "Asset folder (Shaders/, Textures/, Scripts/)");
    CLI::Option* msaaOption =
        app.add_option("--msaa", msaa,
                       "Multisample count for screenshots: 1 (off) or 4; default 4, or the most the GL driver has")
            ->capture_default_str();
    app.add_flag("--no-shader-cache", out.noShaderCache,
                 "Tell Mesa not to write its shader cache (under $HOME/.cache by default)");
    app.add_flag("--report", out.report, "Write report.html in the output folder: the run in a browser, offline");
    app.add_option("--junit", out.junit, "Write JUnit XML, one test case per expect line, to NAME.xml in the output folder");
    app.add_option("--video", out.video,
                   "Draw every frame and encode them to NAME in the output folder: .mp4 (H.264), .webm (VP9) or .gif");
    app.add_option("--video-fps", out.videoFps, "Frames per second of the video (default 60, the script's rate)")
        ->check(CLI::Range(1, Rendering::MaxVideoFps));
    app.add_option("--video-encoder", out.videoEncoder,
                   "libavcodec encoder for --video (default: libx264, libvpx-vp9 or gif by the extension)");
    app.add_option("--video-pace", out.videoPace,
                   "real: the script's frames at --video-fps; hold: each screenshot also held 1 s, each click 0.5 s; "
                   "auto: hold for a script under 10 s")
        ->check(CLI::IsMember({"auto", "real", "hold"}))
        ->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11's messages quote the arguments: its error text goes out escaped, as every line.
        std::ostringstream help, error;
        const int code = app.exit(e, help, error);
        std::fputs(help.str().c_str(), stdout);
        SayError("%s", error.str().c_str());
        return code == 0 ? ExitCode::Success : ExitCode::BadUsage;
    }
    if (script->count() > 0 && out.script.empty()) {
        SayError("script: the script argument is empty; give a file name, or none for the default script\n");
        return ExitCode::BadUsage;
    }
    if (out.outDir.empty()) {
        SayError("--out: the output folder name is empty\n");
        return ExitCode::BadUsage;
    }
    if (app.count("--scene") > 0 && out.scene.empty()) {
        SayError("--scene: the scene file name is empty; give a file, or leave --scene out for the default world\n");
        return ExitCode::BadUsage;
    }
    if (!out.junit.empty()) {
        if (const std::string why = CheckOutputName(out.junit, ".xml"); !why.empty()) {
            SayError("--junit: name '%s' %s (it is written inside --out)\n", out.junit.c_str(), why.c_str());
            return ExitCode::BadUsage;
        }
    }
    if (!out.video.empty()) {
        const Rendering::VideoFormat* format = Rendering::VideoFormatFor(out.video);
        if (!format) {
            SayError("--video: '%s' has an unknown video extension; use %s\n", out.video.c_str(),
                     Rendering::KnownVideoFormats().c_str());
            return ExitCode::BadUsage;
        }
        if (const std::string why = CheckOutputName(out.video, format->extension); !why.empty()) {
            SayError("--video: name '%s' %s (it is written inside --out)\n", out.video.c_str(), why.c_str());
            return ExitCode::BadUsage;
        }
    } else if (!out.videoEncoder.empty()) {
        SayError("--video-encoder: given without --video\n");
        return ExitCode::BadUsage;
    }
    if (msaa != "1" && msaa != "4") {
        SayError("--msaa: '%s' is not allowed; use 1 (no multisampling) or 4\n", msaa.c_str());
        return ExitCode::BadUsage;
    }
    out.msaa = msaa == "1" ? 1 : 4;
    out.msaaGiven = msaaOption->count() > 0;
    if (out.updateGoldens && std::getenv("CI") && std::string(std::getenv("CI")) == "true") {
        SayError("--update-goldens is refused under CI=true: CI compares goldens and never rewrites them\n");
        return ExitCode::BadUsage;
    }
    if (!size.empty()) {
        static const std::regex sizePattern("([0-9]{1,5})x([0-9]{1,5})");
        std::smatch m;
        if (!std::regex_match(size, m, sizePattern)) {
            SayError("--size: '%s' is not WIDTHxHEIGHT (e.g. 1280x720)\n", size.c_str());
            return ExitCode::BadUsage;
        }
        out.width = std::stoi(m[1]);
        out.height = std::stoi(m[2]);
        if (out.width < 1 || out.height < 1 || out.width > 16384 || out.height > 16384) {
            SayError("--size: %dx%d is outside 1x1..16384x16384\n", out.width, out.height);
            return ExitCode::BadUsage;
        }
        out.sizeGiven = true;
    }
    return std::nullopt;
}
