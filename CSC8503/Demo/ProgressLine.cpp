#include "ProgressLine.h"

#include <cstdio>

using namespace NCL::CSC8503;

ProgressLine::ProgressLine(bool enabled) : enabled(enabled), start(Clock::now()), last(start) {}

void ProgressLine::Update(std::int64_t done, std::int64_t total) {
    if (!enabled || total <= 0) {
        return;
    }
    const Clock::time_point now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    if (elapsed < 0.5 || (shown && now - last < std::chrono::milliseconds(250))) {
        return;
    }
    last = now;
    const double rate = done > 0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    std::fprintf(stderr, "\rframe %lld of %lld (%d%%), %.1f frames/s, %.0f s left\033[K", static_cast<long long>(done),
                 static_cast<long long>(total), static_cast<int>(100 * done / total), rate, left);
    std::fflush(stderr);
    shown = true;
}

void ProgressLine::Clear() {
    if (shown) {
        std::fprintf(stderr, "\r\033[K");
        std::fflush(stderr);
        shown = false;
    }
}
