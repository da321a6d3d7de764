// What a frame's observers do (screenshot, pickmap, expect), and what the run records of each
// frame for its report, JUnit file and video. The frame loop itself is DemoRun.cpp.
#include "DemoSession.h"

#include "Expectations.h"
#include "PNGWriter.h"
#include "PictureChecks.h"

#include <cstdio>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

void DemoSession::RecordFrame(const ScriptFrame& frame, const InputState& input) {
    RunRecord& record = writers.Record();
    frameIndex = frame.index;
    frameClicks.clear();
    if (frame.source) {
        record.LineRan(frame.source->line, frame.index);
        if (frame.source->type == ScriptCommandType::Click && input.mouse.ButtonDown(frame.source->button)) {
            frameClicks.push_back(input.mouse.GetAbsolutePosition());
        }
    }
    for (const ScriptCommand* c : frame.before) record.LineRan(c->line, frame.index);
    for (const ScriptCommand* c : frame.after) record.LineRan(c->line, frame.index);
}

int DemoSession::EncodeFrame(const ScriptFrame& frame, const InputState& input, bool& drawn) {
    if (!writers.WantsEveryFrame()) {
        return -1;
    }
    if (!imageIsFrame) {
        if (Status s = Capture(false, input, drawn); !s) {
            return Fail(ExitBadEnvironment, "--video: frame " + std::to_string(frame.index) + ": " + s.Message());
        }
    }
    if (Status s = writers.AddFrame(image); !s) {
        return Fail(ExitIOFailure, "--video: " + s.Message());
    }
    return -1;
}

Status DemoSession::Capture(bool pick, const InputState& input, bool& drawn) {
    imageIsFrame = false;
    if (pick) {
        return renderer->RenderPickMap(game->GetWorld(), image);
    }
    RenderFrameOptions frameOptions;
    frameOptions.cursor = input.mouse.GetAbsolutePosition();
    Status s = drawn ? Status::Ok() : renderer->Render(game->GetWorld(), frameOptions);
    drawn = drawn || s.IsOk();
    if (s) {
        s = renderer->ReadPixels(image);
        imageIsFrame = s.IsOk();
    }
    return s;
}

int DemoSession::Observe(const ScriptCommand& c, const InputState& input, bool& drawn) {
    const Script& script = runner->GetScript();
    switch (c.type) {
        case ScriptCommandType::Screenshot:
        case ScriptCommandType::Pickmap: {
            const bool pick = c.type == ScriptCommandType::Pickmap;
            Status s = Capture(pick, input, drawn);
            if (!s) {
                return Fail(ExitBadEnvironment, Place(script, c) + ": " + s.Message());
            }
            if (Status w = WritePNG(*out, c.name, image); !w) {
                return Fail(ExitIOFailure, Place(script, c) + ": " + w.Message());
            }
            Say("wrote %s\n", out->Display(c.name).c_str());
            ++(pick ? totals.pickmaps : totals.screenshots);
            writers.Record().captures.push_back({c.name, pick, c.line, frameIndex, frameClicks});
            return -1;
        }
        case ScriptCommandType::ExpectImage:
        case ScriptCommandType::ExpectPick: {
            const auto checkStart = std::chrono::steady_clock::now();
            const bool pick = c.type == ScriptCommandType::ExpectPick;
            Status s = Capture(pick, input, drawn);
            if (!s) {
                return Fail(ExitBadEnvironment, Place(script, c) + ": " + s.Message());
            }
            const PictureCheck r = pick ? CheckPickExpectation(c, image, game->GetWorld())
                                        : CheckImageExpectation(c, script.fileName, image,
                                                                context->Info().renderer, options.updateGoldens);
            if (!r.error.empty()) {
                return Fail(ExitIOFailure, Place(script, c) + ": " + r.error);
            }
            for (const auto& [name, picture] : r.pictures) {
                if (Status w = WritePNG(*out, name, picture); !w) {
                    return Fail(ExitIOFailure, Place(script, c) + ": " + w.Message());
                }
            }
            ++(r.passed ? totals.expectPassed : totals.expectFailed);
            RecordExpectation(c, r.passed, r.why, checkStart);
            if (!r.passed) {
                for (const auto& picture : r.pictures) {
                    writers.Record().expectations.back().pictures.push_back(picture.first);
                }
                SayError("%s: expectation failed: %s\n", Place(script, c).c_str(), r.why.c_str());
                for (const auto& picture : r.pictures) {
                    SayError("  wrote %s\n", out->Display(picture.first).c_str());
                }
            } else if (options.updateGoldens && !pick) {
                Say("%s\n", r.why.c_str());
            }
            return -1;
        }
        case ScriptCommandType::ExpectSees:
        case ScriptCommandType::ExpectSelected:
        case ScriptCommandType::ExpectHit:
        case ScriptCommandType::ExpectDistance: {
            std::string why;
            const auto checkStart = std::chrono::steady_clock::now();
            const bool passed = CheckExpectation(c, *game, why);
            RecordExpectation(c, passed, why, checkStart);
            if (passed) {
                ++totals.expectPassed;
            } else {
                ++totals.expectFailed;
                SayError("%s: expectation failed: %s\n", Place(script, c).c_str(), why.c_str());
            }
            return -1;
        }
        default:
            return -1;
    }
}

void DemoSession::RecordExpectation(const ScriptCommand& c, bool passed, const std::string& why,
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
    e.frame = frameIndex;
    e.passed = passed;
    e.why = why;
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - checkStart).count();
    record.expectations.push_back(std::move(e));
}
