#pragma once
// A progress line on stderr while a long run draws its frames: "frame 120 of 2000 (6%), 45.2
// frames/s, 41 s left", rewritten in place with '\r'. Only when stderr is a terminal (a log or a
// pipe gets none), only once the run has taken half a second, at most four times a second.
// Clear() removes it before any other line is printed, so messages never land inside it.
#include <chrono>
#include <cstdint>

namespace NCL::CSC8503 {
    class ProgressLine {
    public:
        // `enabled`: usually isatty(STDERR_FILENO).
        explicit ProgressLine(bool enabled);
        void Update(std::int64_t done, std::int64_t total);
        void Clear();

    private:
        using Clock = std::chrono::steady_clock;
        bool enabled;
        bool shown = false;
        Clock::time_point start;
        Clock::time_point last;
    };
}
