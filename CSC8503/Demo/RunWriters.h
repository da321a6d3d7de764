#pragma once
// The outputs about the whole run, beside the screenshots and the event log: --video (every
// frame drawn and encoded as the run goes), --junit and --report (written at the end from the
// RunRecord). Each goes through the output folder: the names are planned with the script's
// (OutputPlan.h), the video is a PendingFile that appears only when it is whole, the others are
// written by atomic replacement. A run that stops early (an error, SIGINT, SIGTERM) leaves none
// of them, and no temporary.
#include "DemoOptions.h"
#include "OutputFolder.h"
#include "OutputPlan.h"
#include "RunRecord.h"
#include "Status.h"
#include "VideoEncoder.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace NCL::CSC8503 {
    class RunWriters {
    public:
        explicit RunWriters(const DemoOptions& options) : options(options) {}

        // --report, --junit and --video as names inside --out.
        std::vector<RunOutput> Planned() const;
        // Before anything is written: the video's size (BadUsage) and encoder (BadEnvironment).
        std::optional<ExitCode> CheckVideo(int width, int height) const;
        // Starts the video in `out` (its encoder opened, its header written); the exit code on failure.
        std::optional<ExitCode> OpenVideo(Rendering::OutputFolder& out, int width, int height);
        bool WantsEveryFrame() const { return video != nullptr; }
        // `periods`: how many frame periods of the video it stays on screen.
        Rendering::Status AddFrame(const Rendering::Image& frame, std::int64_t periods = 1) {
            return video->AddFrame(frame, periods);
        }

        RunRecord& Record() { return record; }

        // Finishes and commits the video, then writes the JUnit file and the report. `written`
        // gets each name written, in that order. Fails with the file's message (exit 4).
        Rendering::Status Finish(Rendering::OutputFolder& out, std::vector<std::string>& written);

    private:
        const DemoOptions& options;
        RunRecord record;
        Rendering::PendingFile videoFile;
        std::unique_ptr<Rendering::VideoEncoder> video;
    };
}
