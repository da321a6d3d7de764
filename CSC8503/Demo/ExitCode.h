#pragma once
// The demo's exit codes, as docs/robustness.md's exit-code table and --help list them.
namespace NCL::CSC8503 {
    enum class ExitCode : int {
        Success = 0,          // the script ran and every expectation held
        ExpectFailed = 1,     // the script ran but an `expect` line did not hold
        BadUsage = 2,         // bad command line or a bad script (nothing was run)
        BadEnvironment = 3,   // no GL backend works, the assets are missing or broken, or no video encoder
        IOFailure = 4,        // an output could not be written, or another run holds the output folder
        Interrupted = 130,    // stopped by SIGINT after the current frame (128 + 2)
        Terminated = 143      // stopped by SIGTERM after the current frame (128 + 15)
    };

    // The process exit status of `code`.
    constexpr int ExitStatus(ExitCode code) { return static_cast<int>(code); }
}
