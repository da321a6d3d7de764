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
    while (s.next < script.commands.size() && IsObserver(script.commands[s.next])) {
        if (out) {
            out->after.push_back(&script.commands[s.next]);
        }
        ++s.next;
    }
}

void ScriptRunner::ReleaseAfter(State& s, const ScriptCommand& c) {
    if (const auto* click = std::get_if<Commands::Click>(&c)) {
        s.edits.push_back({static_cast<int>(click->button), true, false});
    } else if (const auto* tap = std::get_if<Commands::Tap>(&c)) {
        s.edits.push_back({static_cast<int>(tap->key), false, false});
    } else if (const auto* hold = std::get_if<Commands::Hold>(&c)) {
        s.edits.push_back({static_cast<int>(hold->key), false, false});
    }
}

bool ScriptRunner::FreshPress(State& s, ScriptFrame* out, const ScriptCommand& c, const PressOf& press) const {
    if (s.phase == 0) {
        s.phase = 1;
        if (press.pointer) {
            s.pointer = *press.pointer;
            s.pointerSet = true;
        }
        const bool downBefore = press.isButton ? s.input.mouse.ButtonDown(static_cast<MouseButtons>(press.index))
                                               : s.input.keyboard.KeyDown(static_cast<KeyboardKeys>(press.index));
        if (downBefore) {
            // A fresh press needs a frame with it up first.
            s.edits.push_back({press.index, press.isButton, false});
            Emit(s, out, &c);
            return true;
        }
    }
    s.phase = 0;
    s.edits.push_back({press.index, press.isButton, true});
    ++s.next;
    Emit(s, out, &c);
    if (press.frames > 1) {
        s.repeatRemaining = press.frames - 1;
        s.repeatCommand = &c;
    } else {
        ReleaseAfter(s, c);
        TakeObservers(s, out);
    }
    return true;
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
        // Each visitor returns true when it made a frame; false for a state change, which waits.
        const bool framed = std::visit(Overloaded{
            [&](const Commands::Window&) {
                s.before.push_back(&c);
                ++s.next;
                return false;
            },
            [&](const Commands::Camera&) {
                s.before.push_back(&c);
                s.dirty = true;
                ++s.next;
                return false;
            },
            [&](const Commands::Mouse& m) {
                s.pointer = m.pixel;
                s.pointerSet = true;
                s.dirty = true;
                ++s.next;
                return false;
            },
            [&](const Commands::Press& p) {
                s.edits.push_back({static_cast<int>(p.key), false, true});
                s.dirty = true;
                ++s.next;
                return false;
            },
            [&](const Commands::Release& r) {
                s.edits.push_back({static_cast<int>(r.key), false, false});
                s.dirty = true;
                ++s.next;
                return false;
            },
            [&](const Commands::Move& m) {
                s.motion = m.motion;
                ++s.next;
                Emit(s, out, &c);
                TakeObservers(s, out);
                return true;
            },
            [&](const Commands::Wheel& w) {
                s.wheel = w.notches;
                ++s.next;
                Emit(s, out, &c);
                TakeObservers(s, out);
                return true;
            },
            [&](const Commands::Tap& t) {
                return FreshPress(s, out, c, {static_cast<int>(t.key), false, std::nullopt, 1});
            },
            [&](const Commands::Hold& h) {
                return FreshPress(s, out, c, {static_cast<int>(h.key), false, std::nullopt, h.frames});
            },
            [&](const Commands::Click& k) {
                return FreshPress(s, out, c, {static_cast<int>(k.button), true, k.pixel, 1});
            },
            [&](const Commands::Wait& w) {
                ++s.next;
                Emit(s, out, &c);
                if (w.frames > 1) {
                    s.repeatRemaining = w.frames - 1;
                    s.repeatCommand = &c;
                } else {
                    TakeObservers(s, out);
                }
                return true;
            },
            [&](const Observation&) {
                // Reached only when the latest frame does not show the current state (or no
                // frame has run): run one that does, and observe it.
                Emit(s, out, &c);
                TakeObservers(s, out);
                return true;
            },
        }, c);
        if (framed) {
            return true;
        }
    }

    if (s.dirty) {
        Emit(s, out, nullptr);
        return true;
    }
    return false;
}
