#pragma once
#include "DemoOptions.h"

namespace NCL::CSC8503 {
    // Runs the demo as the command line asked: checks the whole script, creates the output folder,
    // a GL context and the renderer, then plays the script frame by frame through TutorialGame,
    // writing events.jsonl, the screenshots and pick maps, and checking the expectations.
    // Prints each file written and a summary line to stdout, each failure to stderr naming the
    // place.
    ExitCode RunDemo(const DemoOptions& options);

    // For the executable (not for tests that call RunDemo in-process): SIGPIPE and SIGXFSZ
    // ignored, so a closed stdout or a file size limit is an error the run reports (exit 4);
    // SIGINT and SIGTERM stop the run after the current frame (exit 130 / 143).
    void InstallDemoSignalHandlers();
}
