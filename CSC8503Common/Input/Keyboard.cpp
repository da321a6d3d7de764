#include "Keyboard.h"

using namespace NCL;

namespace {
    bool IsKey(KeyboardKeys key) { return key != KeyboardKeys::MAXVALUE; }
}

bool Keyboard::KeyDown(KeyboardKeys key) const {
    return IsKey(key) && keyStates[static_cast<int>(key)];
}

bool Keyboard::KeyHeld(KeyboardKeys key) const {
    return IsKey(key) && keyStates[static_cast<int>(key)] && holdStates[static_cast<int>(key)];
}

bool Keyboard::KeyPressed(KeyboardKeys key) const {
    return IsKey(key) && keyStates[static_cast<int>(key)] && !holdStates[static_cast<int>(key)];
}

void Keyboard::SetKeyState(KeyboardKeys key, bool down) {
    if (IsKey(key)) {
        keyStates[static_cast<int>(key)] = down;
    }
}

void Keyboard::UpdateFrameState() {
    holdStates = keyStates;
}

void Keyboard::ReleaseAll() {
    keyStates.fill(false);
}
