// The frame loop: script -> input -> GameLoop -> rays, log, observers, video; and a stop on a signal.
#include "DemoSession.h"

#include <cassert>
#include <csignal>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;
using namespace NCL::Rendering;

ExitCode DemoSession::Stop(int sig) {
    const Status closed = log.Close();
    if (out) {
        out->RemoveStaleTemporaries();
    }
    const char* name = sig == SIGINT ? "SIGINT" : "SIGTERM";
    SayError("stopped by %s after frame %lld: wrote %s (%zu whole lines), %d screenshots, %d pickmaps%s\n", name,
             static_cast<long long>(totals.frames), out ? out->Display(EventLogName).c_str() : EventLogName,
             log.LinesWritten(), totals.screenshots, totals.pickmaps,
             options.dumpScene.empty() && writers.Planned().empty() ? "" : "; no scene dump, report, JUnit file or video");
    if (!closed) {
        SayError("%s\n", closed.Message().c_str());
    }
    Say("frames %lld, rays %zu, screenshots %d, pickmaps %d, stopped by %s\n", static_cast<long long>(totals.frames),
        totals.rays, totals.screenshots, totals.pickmaps, name);
    return sig == SIGINT ? ExitCode::Interrupted : ExitCode::Terminated;
}

ExitCode DemoSession::Play() {
    InputState input;
    ScriptFrame frame;
    while (runner->NextFrame(input, frame)) {
        if (PendingStopSignal() != 0) {
            return Stop(PendingStopSignal());
        }
        std::optional<CameraPlacement> camera;
        if (const auto code = ApplyBefore(frame, camera)) {
            return *code;
        }
        const std::vector<RayEvent>& events = loop->Step(frame.dt, input, camera);
        RecordFrame(frame, input, game->GetFrame());
        if (!events.empty()) {
            if (Status s = out->CheckStillThere(); !s) {
                return Fail(ExitCode::IOFailure, out->Display(EventLogName) + ": not written: " + s.Message());
            }
        }
        for (const RayEvent& e : events) {
            ++totals.rays;
            if (Status s = log.Append(e); !s) {
                return Fail(ExitCode::IOFailure, s.Message());
            }
            assert(e.frame == frameNumber);
            if (options.report) {
                writers.Record().rays.push_back(e);  // only the report lists them: memory stays flat otherwise
            }
        }
        bool drawn = false;  // only frames someone looks at are drawn; the pixels are the same
        imageIsFrame = false;
        for (const ScriptCommand* c : frame.after) {
            if (const auto code = Observe(*c, input, drawn)) {
                return *code;
            }
        }
        if (const auto code = EncodeFrame(input, drawn)) {
            return *code;
        }
        totals.frames = runner->FramesRun();
        progressLine.Update(totals.frames, runner->TotalFrames());
    }
    if (PendingStopSignal() != 0) {
        return Stop(PendingStopSignal());
    }
    return Finish();
}

std::optional<ExitCode> DemoSession::ApplyBefore(const ScriptFrame& frame, std::optional<CameraPlacement>& camera) {
    for (const ScriptCommand* c : frame.before) {
        if (const auto* window = std::get_if<Commands::Window>(c);
            window && (window->width != width || window->height != height)) {
            width = window->width;
            height = window->height;
            if (Status s = renderer->Resize(width, height); !s) {
                return Fail(ExitCode::BadEnvironment, FramebufferAdvice(s.Message(), width, height, renderer->Samples()));
            }
            loop->SetScreenSize(Vector2(static_cast<float>(width), static_cast<float>(height)));
        } else if (const auto* placed = std::get_if<Commands::Camera>(c)) {
            camera = CameraPlacement{placed->position, placed->pitch, placed->yaw};
        }
    }
    return std::nullopt;
}
