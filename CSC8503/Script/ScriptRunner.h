#pragma once
// Turns a parsed Script into frames: for each frame, the input state (keyboard and mouse) and
// the commands due on it. Every frame lasts ScriptFrameTime (1/60 s); the commands themselves
// are listed in ScriptCommand.h. The frame rules:
//  - window, camera, mouse, press and release take no frame; what they change shows from the
//    next frame on (window and camera in that frame's `before` list).
//  - move, wheel, tap and click take 1 frame; hold and wait take FRAMES.
//  - tap, hold and click always make a fresh press: if the key or button was down in the frame
//    before, one frame with it up is run first (`click LEFT` twice is 3 frames: down, up, down).
//    What they press is up again from the frame after.
//  - Observers (screenshot, pickmap, expect) take no frame: they run after the latest frame has
//    been updated and drawn (its `after` list). If a state change came after the latest frame (or
//    no frame has run yet), one frame is run first to show it, so "camera ... / screenshot a.png"
//    captures the new view; the ups after tap/hold/click do not count, so "click LEFT 10 10 /
//    expect selected cube" checks the click frame itself.
//  - At the end, a state change not yet shown gets one last frame.
// Counting frames from 1, as the demo numbers them:
//   tap Q, wait 2            -> 3 frames: Q pressed in frame 1, up in frames 2 and 3.
//   press W, wait 3, release W, screenshot a.png -> 4 frames: W down 1-3, up in 4, shot after 4.
//   window 800 600           -> 0 frames (nothing to show).
#include "InputState.h"
#include "ScriptParser.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace NCL::CSC8503 {
    // What one frame asks of the game, besides its input state.
    struct ScriptFrame {
        float dt = ScriptFrameTime;          // always 1/60 s
        const ScriptCommand* source = nullptr;   // the command that made this frame; null for the
                                                 // final frame that shows trailing state changes
        std::vector<const ScriptCommand*> before;  // window, camera: apply before updating the game
        std::vector<const ScriptCommand*> after;   // screenshot, pickmap, expect: run after the game
                                                   // has updated and the frame is drawn, in order
    };

    class ScriptRunner {
    public:
        // Takes the script; pointers in ScriptFrame point into it and live as long as the runner.
        // The mouse starts at the centre of the window, bounded to it; every key and button up.
        explicit ScriptRunner(Script script);

        ScriptRunner(const ScriptRunner&) = delete;
        ScriptRunner& operator=(const ScriptRunner&) = delete;

        // Runs the next frame: writes its input state to `input` (a whole copy: the caller's
        // previous contents do not matter) and its actions to `frame`. Returns false, leaving
        // both untouched, once the script has no frames left.
        bool NextFrame(InputState& input, ScriptFrame& frame);

        // True once NextFrame has returned every frame.
        bool Finished() const;
        // Frames NextFrame has returned so far: a count, not a frame number.
        std::int64_t FramesRun() const { return state.framesRun; }
        // How many frames NextFrame will return in all; computed on construction in time
        // proportional to the number of commands, not frames.
        std::int64_t TotalFrames() const { return totalFrames; }
        const Script& GetScript() const { return script; }

    private:
        struct Edit {
            int index;        // key value, or button value for a button edit
            bool isButton;
            bool down;
        };

        struct State {
            InputState input;                     // as of the latest frame
            std::vector<Edit> edits;              // applied, in order, at the next frame
            std::vector<const ScriptCommand*> before;
            Maths::Vector2 pointer;               // valid when pointerSet
            bool pointerSet = false;
            Maths::Vector2 motion;
            int wheel = 0;
            bool dirty = false;                   // a state command is not yet shown
            std::size_t next = 0;                 // next command to read
            int phase = 0;                        // tap/hold/click: 1 once the up frame is done
            std::int64_t repeatRemaining = 0;     // frames left of a wait/hold, after its first
            const ScriptCommand* repeatCommand = nullptr;
            std::int64_t framesRun = 0;
        };

        // What tap, hold and click press: a key or a button, where the pointer goes, for how long.
        struct PressOf {
            int index;                            // key value, or button value when isButton
            bool isButton;
            std::optional<Maths::Vector2> pointer;
            std::int64_t frames;
        };

        bool Step(State& s, ScriptFrame* out) const;
        bool FreshPress(State& s, ScriptFrame* out, const ScriptCommand& c, const PressOf& press) const;
        void Emit(State& s, ScriptFrame* out, const ScriptCommand* source) const;
        void TakeObservers(State& s, ScriptFrame* out) const;
        static void ReleaseAfter(State& s, const ScriptCommand& c);

        Script script;
        State state;
        std::int64_t totalFrames = 0;
    };
}
