#pragma once
// Keyboard state for one frame, with the tutorial framework's (NCL) semantics, sampled once per
// frame: a key down and up between two UpdateFrameState calls is never seen. Set by the caller
// (the script runner): UpdateFrameState() at the start of each frame, then SetKeyState.
#include "KeyboardKeys.h"

#include <array>

namespace NCL {
    class Keyboard {
    public:
        Keyboard() = default;

        // Down this frame / down this frame and the frame before / down this frame but not the
        // frame before (the first frame of a press). MAXVALUE reads as up.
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
