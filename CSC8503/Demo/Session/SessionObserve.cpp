// What a frame's observers do (screenshot, pickmap, expect) and the video's frame: each draws the
// frame (or its pick map) at most once and reads it back.
#include "DemoSession.h"

#include "Expectations.h"
#include "PNGWriter.h"
#include "PictureChecks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

std::optional<ExitCode> DemoSession::EncodeFrame(const InputState& input, bool& drawn) {
    if (!writers.WantsEveryFrame()) {
        return std::nullopt;
    }
    if (!imageIsFrame) {
        if (Status s = Capture(false, input, drawn); !s) {
            return Fail(ExitCode::BadEnvironment, "--video: frame " + std::to_string(frameNumber) + ": " + s.Message());
        }
    }
    std::int64_t periods = 1;
    if (videoHolds) {
        const auto& captures = writers.Record().captures;
        const bool shot = std::any_of(captures.rbegin(), captures.rend(), [&](const RecordedCapture& c) {
            return c.frame == frameNumber && !c.pickmap;
        });
        const double hold = shot ? VideoHoldSeconds : !frameClicks.empty() ? VideoHoldSeconds / 2.0 : 0.0;
        periods = std::max<std::int64_t>(1, std::llround(hold * options.videoFps));
    }
    if (Status s = writers.AddFrame(image, periods); !s) {
        return Fail(ExitCode::IOFailure, "--video: " + s.Message());
    }
    return std::nullopt;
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

std::optional<ExitCode> DemoSession::WriteCapture(const CommandPlace& at, const std::string& file, bool pick,
                                                  const InputState& input, bool& drawn) {
    const Script& script = runner->GetScript();
    if (Status s = Capture(pick, input, drawn); !s) {
        return Fail(ExitCode::BadEnvironment, Place(script, at) + ": " + s.Message());
    }
    if (Status w = WritePNG(*out, file, image); !w) {
        return Fail(ExitCode::IOFailure, Place(script, at) + ": " + w.Message());
    }
    Say("wrote %s\n", out->Display(file).c_str());
    ++(pick ? totals.pickmaps : totals.screenshots);
    writers.Record().captures.push_back({file, pick, at.line, frameNumber, frameClicks});
    return std::nullopt;
}

template <class Expect>
std::optional<ExitCode> DemoSession::CheckPicture(const Expect& expect, const InputState& input, bool& drawn) {
    constexpr bool pick = std::is_same_v<Expect, Commands::ExpectPick>;
    const Script& script = runner->GetScript();
    const auto checkStart = std::chrono::steady_clock::now();
    if (Status s = Capture(pick, input, drawn); !s) {
        return Fail(ExitCode::BadEnvironment, Place(script, expect) + ": " + s.Message());
    }
    PictureCheck r;
    if constexpr (pick) {
        r = CheckPickExpectation(expect, image, game->GetWorld());
    } else {
        r = CheckImageExpectation(expect, script.fileName, pictureStems.at(expect.line), image, context->Info().renderer,
                                  options.updateGoldens);
    }
    if (!r.error.empty()) {
        return Fail(ExitCode::IOFailure, Place(script, expect) + ": " + r.error);
    }
    for (const auto& [name, picture] : r.pictures) {
        if (Status w = WritePNG(*out, name, picture); !w) {
            return Fail(ExitCode::IOFailure, Place(script, expect) + ": " + w.Message());
        }
    }
    ++(r.passed ? totals.expectPassed : totals.expectFailed);
    RecordExpectation(expect, r.passed, r.why, checkStart);
    if (!r.passed) {
        for (const auto& picture : r.pictures) {
            writers.Record().expectations.back().pictures.push_back(picture.first);
        }
        SayError("%s: expectation failed: %s\n", Place(script, expect).c_str(), r.why.c_str());
        for (const auto& picture : r.pictures) {
            SayError("  wrote %s\n", out->Display(picture.first).c_str());
        }
    } else if (options.updateGoldens && !pick) {
        Say("%s\n", r.why.c_str());
    }
    return std::nullopt;
}

template <class Expect>
std::optional<ExitCode> DemoSession::CheckGame(const Expect& expect) {
    std::string why;
    const auto checkStart = std::chrono::steady_clock::now();
    const bool passed = CheckExpectation(expect, *game, why);
    RecordExpectation(expect, passed, why, checkStart);
    if (passed) {
        ++totals.expectPassed;
    } else {
        ++totals.expectFailed;
        SayError("%s: expectation failed: %s\n", Place(runner->GetScript(), expect).c_str(), why.c_str());
    }
    return std::nullopt;
}

std::optional<ExitCode> DemoSession::Observe(const ScriptCommand& c, const InputState& input, bool& drawn) {
    return std::visit(Overloaded{
        [&](const Commands::Screenshot& s) { return WriteCapture(s, s.file, false, input, drawn); },
        [&](const Commands::Pickmap& p) { return WriteCapture(p, p.file, true, input, drawn); },
        [&](const Commands::ExpectImage& e) { return CheckPicture(e, input, drawn); },
        [&](const Commands::ExpectPick& e) { return CheckPicture(e, input, drawn); },
        [&](const Commands::ExpectSelected& e) { return CheckGame(e); },
        [&](const Commands::ExpectHit& e) { return CheckGame(e); },
        [&](const Commands::ExpectDistance& e) { return CheckGame(e); },
        [&](const Commands::ExpectSees& e) { return CheckGame(e); },
        [](const CommandPlace&) -> std::optional<ExitCode> { return std::nullopt; },  // not an observer
    }, c);
}
