#include "ScriptRunner.h"

#include <utility>

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

ScriptRunner::ScriptRunner(Script s) : script(std::move(s)) {
    const Maths::Vector2 size(static_cast<float>(script.windowWidth), static_cast<float>(script.windowHeight));
    state.input.mouse.SetAbsolutePositionBounds(size);
    state.input.mouse.SetAbsolutePosition(size * 0.5f);

    // Count by running the schedule without output, skipping the middle of each wait/hold:
    // those frames change nothing, so the state after them is the same either way.
    State count = state;
    while (true) {
        if (count.repeatRemaining > 1) {
            totalFrames += count.repeatRemaining - 1;
            count.repeatRemaining = 1;
        }
        if (!Step(count, nullptr)) {
            break;
        }
        ++totalFrames;
    }
}

bool ScriptRunner::Finished() const {
    return state.framesRun >= totalFrames;
}

bool ScriptRunner::NextFrame(InputState& input, ScriptFrame& frame) {
    ScriptFrame next;
    if (!Step(state, &next)) {
        return false;
    }
    input = state.input;
    frame = std::move(next);
    return true;
}

void ScriptRunner::Emit(State& s, ScriptFrame* out, const ScriptCommand* source) const {
    InputState& in = s.input;
    in.UpdateFrameState();
    for (const Edit& e : s.edits) {
        if (e.isButton) {
            in.mouse.SetButtonState(static_cast<MouseButtons>(e.index), e.down);
        } else {
            in.keyboard.SetKeyState(static_cast<KeyboardKeys>(e.index), e.down);
        }
    }
    s.edits.clear();
    if (s.pointerSet) {
        in.mouse.SetAbsolutePosition(s.pointer);
        s.pointerSet = false;
    }
    if (s.motion.x != 0.0f || s.motion.y != 0.0f) {
        in.mouse.AddMotion(s.motion);
        s.motion = Maths::Vector2();
    }
    if (s.wheel != 0) {
        in.mouse.AddWheelMovement(s.wheel);
        s.wheel = 0;
    }
    if (out) {
        out->index = s.framesRun;
        out->dt = ScriptFrameTime;
        out->source = source;
        out->before = std::move(s.before);
        out->after.clear();
    }
    s.before.clear();
    s.dirty = false;
    ++s.framesRun;
}

void ScriptRunner::TakeObservers(State& s, ScriptFrame* out) const {
    while (s.next < script.commands.size() && IsObserver(script.commands[s.next].type)) {
        if (out) {
            out->after.push_back(&script.commands[s.next]);
        }
        ++s.next;
    }
}

void ScriptRunner::ReleaseAfter(State& s, const ScriptCommand& c) {
    if (c.type == ScriptCommandType::Click) {
        s.edits.push_back({static_cast<int>(c.button), true, false});
    } else if (c.type == ScriptCommandType::Tap || c.type == ScriptCommandType::Hold) {
        s.edits.push_back({static_cast<int>(c.key), false, false});
    }
}

bool ScriptRunner::Step(State& s, ScriptFrame* out) const {
    if (s.repeatRemaining > 0) {
        --s.repeatRemaining;
        Emit(s, out, s.repeatCommand);
        if (s.repeatRemaining == 0) {
            ReleaseAfter(s, *s.repeatCommand);
            TakeObservers(s, out);
        }
        return true;
    }

    while (s.next < script.commands.size()) {
        const ScriptCommand& c = script.commands[s.next];
        switch (c.type) {
            case ScriptCommandType::Window:
                s.before.push_back(&c);
                ++s.next;
                break;
            case ScriptCommandType::Camera:
                s.before.push_back(&c);
                s.dirty = true;
                ++s.next;
                break;
            case ScriptCommandType::Mouse:
                s.pointer = c.point;
                s.pointerSet = true;
                s.dirty = true;
                ++s.next;
                break;
            case ScriptCommandType::Press:
            case ScriptCommandType::Release:
                s.edits.push_back({static_cast<int>(c.key), false, c.type == ScriptCommandType::Press});
                s.dirty = true;
                ++s.next;
                break;
            case ScriptCommandType::Move:
            case ScriptCommandType::Wheel:
                if (c.type == ScriptCommandType::Move) {
                    s.motion = c.point;
                } else {
                    s.wheel = c.wheel;
                }
                ++s.next;
                Emit(s, out, &c);
                TakeObservers(s, out);
                return true;
            case ScriptCommandType::Tap:
            case ScriptCommandType::Hold:
            case ScriptCommandType::Click: {
                const bool isButton = c.type == ScriptCommandType::Click;
                const int index = isButton ? static_cast<int>(c.button) : static_cast<int>(c.key);
                if (s.phase == 0) {
                    s.phase = 1;
                    if (isButton && c.hasPoint) {
                        s.pointer = c.point;
                        s.pointerSet = true;
                    }
                    const bool downBefore = isButton ? s.input.mouse.ButtonDown(c.button)
                                                     : s.input.keyboard.KeyDown(c.key);
                    if (downBefore) {
                        // A fresh press needs a frame with it up first.
                        s.edits.push_back({index, isButton, false});
                        Emit(s, out, &c);
                        return true;
                    }
                }
                s.phase = 0;
                s.edits.push_back({index, isButton, true});
                ++s.next;
                Emit(s, out, &c);
                const std::int64_t frames = c.type == ScriptCommandType::Hold ? c.frames : 1;
                if (frames > 1) {
                    s.repeatRemaining = frames - 1;
                    s.repeatCommand = &c;
                } else {
                    ReleaseAfter(s, c);
                    TakeObservers(s, out);
                }
                return true;
            }
            case ScriptCommandType::Wait:
                ++s.next;
                Emit(s, out, &c);
                if (c.frames > 1) {
                    s.repeatRemaining = c.frames - 1;
                    s.repeatCommand = &c;
                } else {
                    TakeObservers(s, out);
                }
                return true;
            case ScriptCommandType::Screenshot:
            case ScriptCommandType::Pickmap:
            case ScriptCommandType::ExpectSelected:
            case ScriptCommandType::ExpectHit:
            case ScriptCommandType::ExpectDistance:
            case ScriptCommandType::ExpectSees:
            case ScriptCommandType::ExpectImage:
            case ScriptCommandType::ExpectPick:
                // Reached only when the latest frame does not show the current state (or no
                // frame has run): run one that does, and observe it.
                Emit(s, out, &c);
                TakeObservers(s, out);
                return true;
        }
    }

    if (s.dirty) {
        Emit(s, out, nullptr);
        return true;
    }
    return false;
}
