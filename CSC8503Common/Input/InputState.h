#pragma once
// Everything the game reads from the user in one frame: the tutorial's
// Window::GetKeyboard() and Window::GetMouse(), as one value the game loop is handed.
#include "Keyboard.h"
#include "Mouse.h"

namespace NCL {
    struct InputState {
        Keyboard keyboard;
        Mouse mouse;

        // Starts a new frame for both devices (see Keyboard/Mouse::UpdateFrameState).
        void UpdateFrameState() {
            keyboard.UpdateFrameState();
            mouse.UpdateFrameState();
        }
    };
}
