#pragma once
// Keyboard state for one frame, with the tutorial framework's (NCL) semantics:
//   KeyDown    - the key is down this frame.
//   KeyHeld    - down this frame AND down the frame before (held for two or more frames).
//   KeyPressed - down this frame but NOT down the frame before (the first frame of a press).
// A key that goes down and up between two calls to UpdateFrameState is never seen: state is
// sampled once per frame, as the window's message pump does in the tutorial.
//
// The headless port has no window, so the state is set programmatically (the script runner
// does this): call UpdateFrameState() once at the start of each frame, then SetKeyState for
// whatever changed. Plain data; copyable.
#include "KeyboardKeys.h"

#include <array>

namespace NCL {
    class Keyboard {
    public:
        Keyboard() = default;

        // Queries. A value that is not a key (MAXVALUE) reads as up.
        bool KeyDown(KeyboardKeys key) const;
        bool KeyHeld(KeyboardKeys key) const;
        bool KeyPressed(KeyboardKeys key) const;

        // Sets whether the key is down in the current frame. Ignores MAXVALUE.
        void SetKeyState(KeyboardKeys key, bool down);

        // Starts a new frame: this frame's states become "the frame before"; the keys stay as
        // they are (a key held down stays down) until SetKeyState changes them.
        void UpdateFrameState();

        // Releases every key in the current frame (the tutorial does this when the window loses
        // focus). The previous frame's states are kept, so KeyHeld/KeyPressed read false.
        void ReleaseAll();

    private:
        std::array<bool, KEYBOARD_MAX> keyStates{};   // down this frame
        std::array<bool, KEYBOARD_MAX> holdStates{};  // down the frame before
    };
}
