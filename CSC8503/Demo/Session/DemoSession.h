#pragma once
// The demo's run as one object, private to the demo library. One file per job: SessionSetup.cpp
// (Start, Abandon), SessionPlay.cpp (the frame loop, Stop), SessionObserve.cpp (screenshots,
// pick maps, expectations, video frames), SessionRecords.cpp (what the run keeps, Finish).
#include "DemoMessages.h"
#include "DemoOptions.h"
#include "DemoScene.h"
#include "EventLog.h"
#include "GameLoop.h"
#include "GameTechRenderer.h"
#include "HeadlessContext.h"
#include "Image.h"
#include "OutputFolder.h"
#include "OutputPlan.h"
#include "ProgressLine.h"
#include "RunWriters.h"
#include "ScriptRunner.h"
#include "TutorialGame.h"

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace NCL::CSC8503 {
    struct RunTotals {
        std::int64_t frames = 0;
        std::size_t rays = 0;
        int screenshots = 0;
        int pickmaps = 0;
        int expectPassed = 0;
        int expectFailed = 0;
    };

    // A framebuffer that cannot be made: the size, the likely reasons and what to try.
    std::string FramebufferAdvice(const std::string& message, int width, int height, int samples);

    // SIGINT or SIGTERM when one has asked the run to stop (InstallDemoSignalHandlers), else 0.
    int PendingStopSignal();
    // Exit 130 or 143 with "stopped by SIG... before the first frame" when a stop is pending, else
    // nothing: Start asks between its steps, so a signal during a long load stops it there.
    std::optional<ExitCode> StoppedBeforeFirstFrame();

    // Everything a run holds once it has started: set up by Start, advanced frame by frame.
    class DemoSession {
    public:
        explicit DemoSession(const DemoOptions& options)
            : options(options), writers(options), progressLine(::isatty(STDERR_FILENO) == 1) {
            SetProgressLine(&progressLine);
        }
        ~DemoSession() { SetProgressLine(nullptr); }
        DemoSession(const DemoSession&) = delete;
        DemoSession& operator=(const DemoSession&) = delete;

        // Parses the script, then creates the output folder, the GL context, the renderer and
        // the log, so that a bad script fails before anything is written. std::nullopt: ready.
        std::optional<ExitCode> Start();
        // Plays the whole script, then Finish (or Stop on a signal). Returns the exit code.
        ExitCode Play();
        // Removes the output folder again when this run created it and failed before the first frame.
        void Abandon();

    private:
        // After the current frame on SIGINT/SIGTERM: closes the log on a whole line, removes
        // temporaries, says what was written. Returns Interrupted or Terminated.
        ExitCode Stop(int sig);
        // The frame's window command resizes; its camera command is returned in `camera`.
        std::optional<ExitCode> ApplyBefore(const ScriptFrame& frame, std::optional<CameraPlacement>& camera);
        // One observer (screenshot, pickmap, expect) on the frame just updated.
        std::optional<ExitCode> Observe(const ScriptCommand& c, const InputState& input, bool& drawn);
        // screenshot, pickmap: the frame or its pick map written to `file`.
        std::optional<ExitCode> WriteCapture(const CommandPlace& at, const std::string& file, bool pick,
                                             const InputState& input, bool& drawn);
        // expect image, expect pick: the picture checked, and on failure written beside the golden's name.
        template <class Expect>
        std::optional<ExitCode> CheckPicture(const Expect& expect, const InputState& input, bool& drawn);
        // expect selected, hit, distance, sees: checked against the game.
        template <class Expect>
        std::optional<ExitCode> CheckGame(const Expect& expect);
        // The current frame (drawn once, with the cursor at the mouse) or its pick map, into `image`.
        Rendering::Status Capture(bool pick, const InputState& input, bool& drawn);
        // With --video: the frame drawn (if no observer drew it) and encoded.
        std::optional<ExitCode> EncodeFrame(const InputState& input, bool& drawn);
        // Notes the frame's number, script lines and clicks in the run's record.
        void RecordFrame(const ScriptFrame& frame, const InputState& input, int number);
        void RecordExpectation(const CommandPlace& at, bool passed, const std::string& why,
                               std::chrono::steady_clock::time_point checkStart);
        // Closes the log, writes the run's own outputs and the scene dump, prints the summary.
        ExitCode Finish();

        const DemoOptions& options;
        std::filesystem::path assets;
        std::unique_ptr<Rendering::OutputFolder> out;
        std::unique_ptr<Rendering::OutputFolder> dumpFolder;  // the --dump-scene folder when it is not --out
        SceneDumpTarget dumpTarget;
        std::map<int, std::string> pictureStems;   // expect image's failure pictures, by line
        bool createdOut = false;
        std::unique_ptr<ScriptRunner> runner;
        std::unique_ptr<Rendering::HeadlessContext> context;
        std::unique_ptr<GameTechRenderer> renderer;
        EventLog log;
        std::shared_ptr<const SceneDescription> scene;
        std::unique_ptr<TutorialGame> game;
        std::unique_ptr<GameLoop> loop;
        RunTotals totals;
        RunWriters writers;
        ProgressLine progressLine;
        std::vector<Maths::Vector2> frameClicks;  // the clicks of the current frame
        int frameNumber = 0;               // the current frame's TutorialGame::GetFrame()
        bool imageIsFrame = false;         // `image` holds the current frame's picture
        bool videoHolds = false;           // the video holds screenshots and clicks (--video-pace)
        std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
        Rendering::Image image;
        int width = 0;
        int height = 0;
    };
}
