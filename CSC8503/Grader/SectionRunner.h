#pragma once
// Runs one section's checks in a child process (fork) with limits, so that the student's code can
// loop, crash or allocate without bound and cost only that section:
//  - CPU time: RLIMIT_CPU (SIGXCPU at the limit, SIGKILL one second later);
//  - wall clock: alarm() in the child and a deadline in the parent (SIGKILL), for code that
//    sleeps or blocks;
//  - memory: RLIMIT_AS on the address space (not with sanitizers, which reserve terabytes of it;
//    there ASan's own hard_rss_limit_mb applies, set by the caller);
//  - no core files (RLIMIT_CORE 0); stdin from /dev/null; what the code prints goes to a file.
// The child writes a line per named call and per finished check to a pipe, and on a fatal signal
// (a crash, SIGXCPU, SIGALRM) the innermost of the student's functions on the stack. A check that
// crashes is that check's failure and the section goes on in a fresh child from the next check; a
// time or memory limit stops the section (its remaining checks are "not run"): a runaway costs
// the section its limit once.
#include "GradeModel.h"

#include <string>

namespace NCL::CSC8503::Grader {
    struct Limits {
        double cpuSeconds = 2.0;
        double wallSeconds = 4.0;
        std::size_t addressSpaceMiB = 256;
        bool sanitized = false;     // no RLIMIT_AS; sanitizer reports parsed from the output
        std::string studentDir;     // absolute; frames in it are the student's file and line
        std::string scratchDir;     // where the children's output files go
    };

    SectionResult RunSection(const SectionDef& section, const Limits& limits);

    // The first "file:line" of `sanitizerOutput` inside `studentDir` (a stack frame or a UBSan
    // "file:line:col: runtime error"), and the report's headline; empty strings when none.
    struct SanitizerFinding {
        std::string headline;  // "heap-buffer-overflow", "runtime error: signed integer overflow ..."
        std::string where;     // "CollisionDetection.cpp:42" (relative to the student folder)
    };
    SanitizerFinding FindSanitizerReport(const std::string& sanitizerOutput, const std::string& studentDir);
}
