#pragma once
// The demo's command line:
//   csc8503-demo [SCRIPT] [--out DIR] [--gl auto|egl-device|egl-surfaceless|osmesa] [--size WxH]
//                [--dump-scene FILE] [--assets DIR] [--msaa 1|4] [--no-shader-cache]
//                [--report] [--junit NAME.xml] [--video NAME.mp4|.webm|.gif] [--video-fps N]
//                [--video-encoder NAME] [--video-pace auto|real|hold]
#include "ExitCode.h"

#include <optional>
#include <string>

namespace NCL::CSC8503 {
    struct DemoOptions {
        std::string script;       // empty: the default script in the asset folder
        std::string outDir = "out";
        std::string gl = "auto";
        int width = 1280;
        int height = 720;
        bool sizeGiven = false;
        std::string dumpScene;    // empty: no dump
        std::string scene;        // --scene FILE.json; empty: <assets>/Scenes/default.json
        bool updateGoldens = false;   // --update-goldens: `expect image` writes its golden
        std::string assets;       // empty: the compiled-in asset folder
        int msaa = 4;
        bool msaaGiven = false;   // --msaa given: a count the driver lacks is an error, not a fallback
        bool noShaderCache = false;  // sets MESA_SHADER_CACHE_DISABLE=true before the GL context
        bool report = false;         // --report: report.html in --out (ReportPage.h)
        std::string junit;           // --junit NAME.xml inside --out (JUnitReport.h); empty: none
        std::string video;           // --video NAME inside --out (Plugins/Video); empty: none
        int videoFps = 60;           // --video-fps, 1..240
        std::string videoEncoder;    // --video-encoder: a libavcodec encoder name; empty: the format's
        // --video-pace: "real" one video frame per script frame; "hold" also keeps each screenshot
        // on screen for VideoHoldSeconds (a click's frame for half that); "auto" holds when the
        // script runs under VideoShortSeconds.
        std::string videoPace = "auto";
        bool stdoutClosed = false;   // set by main when fd 1 was closed at start (reported, exit 4)
    };

    inline constexpr const char* ReportName = "report.html";
    inline constexpr double VideoHoldSeconds = 1.0;
    inline constexpr double VideoShortSeconds = 10.0;

    // Parses argv into `out`. Returns std::nullopt to go on, else the exit code to stop with
    // (Success after --help).
    std::optional<ExitCode> ParseDemoOptions(int argc, char** argv, DemoOptions& out);
}
