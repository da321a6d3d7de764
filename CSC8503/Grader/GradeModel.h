#pragma once
// What the grader grades and what it found: sections of checks (their definitions) and the
// results a section's child process sends back. A check is a small list of cases; it passes when
// every case does, and reports its first failing case, check50-style, in words and numbers.
#include <functional>
#include <string>
#include <vector>

namespace NCL::CSC8503::Grader {
    class CheckContext;

    // How a section counts towards the grade: Required sections decide the exit code; the others
    // are graded and reported apart.
    enum class SectionKind { Required, Theory, FurtherWork, Beyond };
    const char* SectionKindName(SectionKind k);  // "required", "theory", "further work", "beyond"

    struct CheckDef {
        std::string id;     // unique in its section, e.g. "behind-origin"
        std::string title;  // one line, what it checks
        std::function<void(CheckContext&)> run;
    };

    struct SectionDef {
        std::string id;         // "sphere", "aabb", ...
        std::string title;      // "Ray / Sphere Intersection Code"
        SectionKind kind = SectionKind::Required;
        std::string functions;  // the student's functions it calls, for the page and messages
        std::string about;      // what the section covers (Beyond: the bug and a fix)
        std::vector<CheckDef> checks;
    };

    // The first failing case of a check, as check50 prints it.
    struct CaseReport {
        std::string name;      // the case, e.g. "sphere behind the origin"
        std::string cast;      // the ray (or the call) in numbers
        std::string object;    // what it was cast at, and its pose
        std::string expected;  // the oracle's answer
        std::string got;       // what the student's code returned
        std::string note;      // why it matters, or what a fix looks like (may be empty)
    };

    enum class CheckStatus {
        Passed,
        Failed,    // a case gave the wrong answer
        Crashed,   // a signal, an uncaught exception, a sanitizer report or an early exit
        TimedOut,  // CPU or wall-clock limit
        OutOfMemory,
        NotRun     // the section was stopped (a time limit) before this check
    };
    const char* CheckStatusName(CheckStatus s);  // "passed", "failed", "crashed", ...

    struct CheckResult {
        std::string id;
        std::string title;
        CheckStatus status = CheckStatus::NotRun;
        std::string function;  // the student's function running when it failed or stopped
        CaseReport report;     // Failed: the first failing case; Crashed etc.: what happened
        double seconds = 0;
    };

    struct SectionResult {
        const SectionDef* def = nullptr;
        std::vector<CheckResult> checks;  // one per def->checks, in order
        std::string stopped;              // why the section's process stopped early, or ""
        std::string output;               // the tail of what the student's code printed
        double seconds = 0;
        int Passed() const;
        bool AllPassed() const { return Passed() == static_cast<int>(checks.size()); }
    };
}
