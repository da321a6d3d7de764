#pragma once
// What a demo run did, kept for the outputs that describe the whole run afterwards: the HTML
// report (--report, ReportPage.h) and the JUnit XML (--junit, JUnitReport.h). Filled by the frame
// loop (DemoRun.cpp) as it goes; plain data, no GL.
#include "RayEvent.h"
#include "Vector2.h"

#include <cstdint>
#include <string>
#include <vector>

namespace NCL::CSC8503 {
    struct RecordedCapture {
        std::string name;        // inside --out: "03-cube-selected.png"
        bool pickmap = false;
        int line = 0;            // the script line that took it
        std::int64_t frame = 0;  // the frame it shows (RayEvent::frame's numbering, from 1)
        std::vector<Maths::Vector2> clicks;  // pixels clicked in that frame (top-left origin)
    };

    struct RecordedExpectation {
        int line = 0;
        int column = 0;
        std::string text;        // the script line as written, comment and outer blanks removed
        std::int64_t frame = 0;
        bool passed = false;
        std::string why;         // what was found, then what was expected (Expectations.h)
        std::vector<std::string> pictures;  // failed image check: actual, expected, diff names
        double seconds = 0.0;    // time spent checking (drawing and reading included)
    };

    struct RunRecord {
        std::string scriptFile;              // as given on the command line
        std::vector<std::string> scriptLines;  // the script's text, one entry per line
        std::vector<std::int64_t> lineFrame;   // per line (0-based index), the frame it ran on; -1 none
        std::string backend;                 // "egl-surfaceless: llvmpipe ..."
        int width = 0;
        int height = 0;
        int msaa = 1;
        std::string msaaNote;                // why msaa is below the default, "" when it is not
        std::int64_t frames = 0;
        std::vector<RayEvent> rays;
        std::vector<RecordedCapture> captures;
        std::vector<RecordedExpectation> expectations;
        std::string video;                   // the video's name inside --out, "" when none
        std::string timestamp;               // start, ISO 8601 UTC "2026-12-15T06:30:00Z"
        double seconds = 0.0;                // the whole run, wall clock

        int Passed() const;
        int Failed() const;
        // Splits the script's text into scriptLines and sizes lineFrame.
        void SetScript(const std::string& file, const std::string& source);
        // Notes that script line `line` (1-based) ran on `frame` (the first frame wins).
        void LineRan(int line, std::int64_t frame);
    };

    // "YYYY-MM-DDTHH:MM:SSZ" of now.
    std::string UtcTimestamp();
}
