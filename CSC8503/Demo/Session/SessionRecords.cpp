// What the run keeps of each frame for its report and JUnit file, and the end of a run.
#include "DemoSession.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

void DemoSession::RecordFrame(const ScriptFrame& frame, const InputState& input, int number) {
    RunRecord& record = writers.Record();
    frameNumber = number;
    frameClicks.clear();
    if (frame.source) {
        record.LineRan(PlaceOf(*frame.source).line, number);
        const auto* click = std::get_if<Commands::Click>(frame.source);
        if (click && input.mouse.ButtonDown(click->button)) {
            frameClicks.push_back(input.mouse.GetAbsolutePosition());
        }
    }
    for (const ScriptCommand* c : frame.before) record.LineRan(PlaceOf(*c).line, number);
    for (const ScriptCommand* c : frame.after) record.LineRan(PlaceOf(*c).line, number);
}

void DemoSession::RecordExpectation(const CommandPlace& c, bool passed, const std::string& why,
                                    std::chrono::steady_clock::time_point checkStart) {
    RunRecord& record = writers.Record();
    RecordedExpectation e;
    e.line = c.line;
    e.column = c.column;
    if (c.line >= 1 && static_cast<std::size_t>(c.line) <= record.scriptLines.size()) {
        std::string text = record.scriptLines[c.line - 1];
        text = text.substr(0, text.find('#'));
        const std::size_t first = text.find_first_not_of(" \t");
        e.text = first == std::string::npos ? "" : text.substr(first, text.find_last_not_of(" \t") - first + 1);
    }
    e.frame = frameNumber;
    e.passed = passed;
    e.why = why;
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - checkStart).count();
    record.expectations.push_back(std::move(e));
}

ExitCode DemoSession::Finish() {
    if (Status s = log.Close(); !s) {
        return Fail(ExitCode::IOFailure, s.Message());
    }
    RunRecord& record = writers.Record();
    record.frames = totals.frames;
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::vector<std::string> written;
    if (Status s = writers.Finish(*out, written); !s) {
        return Fail(ExitCode::IOFailure, s.Message());
    }
    for (const std::string& name : written) {
        Say("wrote %s\n", out->Display(name).c_str());
    }
    if (!options.dumpScene.empty()) {
        const Vector2 viewport(static_cast<float>(width), static_cast<float>(height));
        const std::string text = DemoSceneDump(*game, viewport, options.dumpScene);
        OutputFolder& folder = dumpTarget.inOutFolder ? *out : *dumpFolder;
        if (Status s = folder.WriteFile(dumpTarget.name, text.data(), text.size()); !s) {
            return Fail(ExitCode::IOFailure, "--dump-scene: " + s.Message());
        }
        Say("wrote %s\n", options.dumpScene.c_str());
    }
    Say("frames %lld, rays %zu, screenshots %d, pickmaps %d, expectations %d passed, %d failed\n",
                static_cast<long long>(totals.frames), totals.rays, totals.screenshots, totals.pickmaps,
                totals.expectPassed, totals.expectFailed);
    if (options.report) {
        Say("report: %s\n", out->Display(ReportName).c_str());
    }
    return totals.expectFailed > 0 ? ExitCode::ExpectFailed : ExitCode::Success;
}
