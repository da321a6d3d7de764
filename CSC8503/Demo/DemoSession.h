#pragma once
// The demo's run, one object: DemoRun.cpp sets it up and plays the frames (Start, Play, Stop,
// Finish); DemoObserve.cpp holds what a frame's observers do (Capture, Observe) and what the run
// records for its report, JUnit file and video. Internal to CSC8503/Demo.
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
        Rendering::Status Capture(bool pick, const InputState& input, bool& drawn);
        // Notes the frame's script lines and clicks in the run's record.
        void RecordFrame(const ScriptFrame& frame, const InputState& input);
        void RecordExpectation(const ScriptCommand& c, bool passed, const std::string& why,
                               std::chrono::steady_clock::time_point checkStart);
        // With --video: the frame drawn (if no observer drew it) and encoded.
        int EncodeFrame(const ScriptFrame& frame, const InputState& input, bool& drawn);
        int Finish();

        const DemoOptions& options;
        std::filesystem::path assets;
        std::unique_ptr<Rendering::OutputFolder> out;
        std::unique_ptr<Rendering::OutputFolder> dumpFolder;  // the --dump-scene folder when it is not --out
        SceneDumpTarget dumpTarget;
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
        std::int64_t frameIndex = 0;
        bool imageIsFrame = false;         // `image` holds the current frame's picture
        std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
        Rendering::Image image;
        int width = 0;
        int height = 0;
    };
}
