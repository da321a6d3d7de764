#pragma once
// A whole grade (every section's result) and the forms it is written in: the terminal's
// check50-style text, JUnit XML (tests/junit/junit.xsd: one <testsuite> per section, one
// <testcase> per check) and a JSON summary for autograders. The HTML page is GradePage.h.
#include "GradeModel.h"
#include "SectionRunner.h"

#include <string>
#include <vector>

namespace NCL::CSC8503::Grader {
    // The grader's exit codes (docs/grading.md's table; tools/grade.sh adds 3 and 4 before it runs).
    enum class GradeExit : int {
        RequiredPassed = 0,  // every required section passed
        RequiredFailed = 1,  // some required check failed, crashed or ran out of time
        BadUsage = 2,        // bad command line
        BadFolder = 3,       // not a student folder: a file is missing or not a regular file
        BuildFailed = 4,     // the student's code did not compile (the first error is printed)
        OutputFailed = 5     // an output file could not be written
    };

    struct Grade {
        std::string studentDir;
        std::vector<SectionResult> sections;
        Limits limits;
        double seconds = 0;
        bool RequiredPassed() const;
        GradeExit Exit() const { return RequiredPassed() ? GradeExit::RequiredPassed : GradeExit::RequiredFailed; }
    };

    // Control characters (other than tab and newline) and invalid UTF-8 replaced by '?', so that
    // what the student's code printed or threw cannot break a terminal, XML 1.0 or JSON.
    std::string CleanText(const std::string& s);

    // `verbose`: every failing check in full, not only each section's first.
    std::string GradeText(const Grade& g, bool verbose);
    std::string GradeJUnit(const Grade& g, const std::string& hostname);
    std::string GradeJson(const Grade& g);
}
