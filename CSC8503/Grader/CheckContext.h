#pragma once
// What a check sees while it runs in a section's child process: it names the student's function
// before each call (so that a crash or a loop is reported against it) and records its first
// failing case.
#include "GradeModel.h"

#include <optional>

namespace NCL::CSC8503::Grader {
    class CheckContext {
    public:
        // `progressFd` receives one line per named call (SectionRunner's protocol); -1: none.
        CheckContext(int progressFd, int checkIndex) : fd(progressFd), index(checkIndex) {}

        // Call right before calling the student's `function`.
        void Calling(const std::string& function);
        const std::string& Function() const { return function; }

        // Records the check's failure; only the first one counts. Returns false, so that a check
        // can write `return ctx.Fail({...});` or `if (!ok) return ctx.Fail(...)`.
        bool Fail(CaseReport report);
        bool Failed() const { return failure.has_value(); }
        const std::optional<CaseReport>& Failure() const { return failure; }

    private:
        int fd;
        int index;
        std::string function;
        std::optional<CaseReport> failure;
    };
}
