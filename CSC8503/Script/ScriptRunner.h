#pragma once
// Turns a parsed Script into frames: for each frame, the input state (keyboard and mouse) and
// the actions due on it. Every frame lasts ScriptFrameTime (1/60 s). Frames are numbered from 0.
//
// THE LANGUAGE. One command per line; '#' starts a comment anywhere on a line; blank lines are
// ignored; words (commands, keys, buttons, "none") are case-insensitive, names are not.
//
// Commands that change state take NO frame; what they change shows from the next frame on:
//   window W H           First command only. Window size in pixels, 1..16384 each. Delivered
//                        in frame 0's `before` list (also in Script::windowWidth/Height).
//   camera X Y Z P Y     Sets the camera (position, pitch -90..90, yaw, degrees), in the next
//                        frame's `before` list: the game applies it before updating that frame.
//   mouse X Y            Warps the pointer to (X, Y) window pixels, top-left origin, inside
//                        [0, W] x [0, H]. A warp is not motion: GetRelativePosition stays zero.
//   press KEY            The key is down from the next frame until `release` (or a tap/hold of
//                        the same key, which ends with it up).
//   release KEY          The key is up from the next frame.
// Commands that take frames:
//   move DX DY           1 frame in which the mouse moved DX, DY raw counts: GetRelativePosition
//                        is (DX, DY) * sensitivity (0.07, NCL's), the pointer moves by (DX, DY),
//                        clamped to the window.
//   wheel N              1 frame with GetWheelMovement() == N (N != 0, |N| <= 1000).
//   tap KEY              1 frame with the key down (KeyPressed true); it is up from the frame after.
//   hold KEY FRAMES      FRAMES frames with the key down (pressed on the first, held on the rest),
//                        up from the frame after.
//   click BUTTON [X Y]   As `mouse X Y` (when given) then 1 frame with the button down
//                        (ButtonPressed true); it is up from the frame after.
//   wait FRAMES          FRAMES frames with nothing new (keys pressed stay down, and read held).
// tap, hold and click always produce a fresh press: if the key or button was down in the frame
// before (say `click LEFT` twice in a row), one frame with it up is run first, so
// `click LEFT` `click LEFT` is 3 frames (down, up, down) and selects twice.
// FRAMES is a whole number 1..10 000 000; the explicit frames of a script add up to at most that.
//
// Commands that observe take no frame of their own; they run after the latest frame has been
// updated and drawn (its `after` list):
//   screenshot NAME.png  Capture the frame to NAME.png under the output folder.
//   pickmap NAME.png     Capture the frame's object-ID picture to NAME.png.
//   expect selected NAME|none   The selected object is NAME / nothing is selected.
//   expect hit NAME|none        The last ray cast hit NAME / missed.
//   expect distance D TOL       The last ray's hit distance is within TOL of D.
// If a state command came after the latest frame (or no frame has run yet), one frame is run
// first to show it, so "camera ... / screenshot a.png" captures the new view. Automatic ups
// after tap/hold/click do not count: "click LEFT 10 10 / expect selected cube" checks the click
// frame itself.
//
// At the end, a state change not yet shown in any frame gets one last frame. So:
//   tap Q, wait 2            -> 3 frames: Q pressed in frame 0, up in frames 1 and 2.
//   press W, wait 3, release W, screenshot a.png -> 4 frames: W down 0-2, up in 3, shot after 3.
//   window 800 600           -> 0 frames (nothing to show).
#include "InputState.h"
#include "ScriptParser.h"

#include <cstdint>
#include <vector>

namespace NCL::CSC8503 {
    // What one frame asks of the game, besides its input state.
    struct ScriptFrame {
        std::int64_t index = 0;              // 0-based frame number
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

        bool Finished() const;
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

        bool Step(State& s, ScriptFrame* out) const;
        void Emit(State& s, ScriptFrame* out, const ScriptCommand* source) const;
        void TakeObservers(State& s, ScriptFrame* out) const;
        static void ReleaseAfter(State& s, const ScriptCommand& c);

        Script script;
        State state;
        std::int64_t totalFrames = 0;
    };
}
