#include "Mouse.h"

#include <algorithm>
#include <climits>
#include <cmath>

using namespace NCL;

namespace {
    bool IsButton(MouseButtons b) {
        return static_cast<int>(b) >= 0 && static_cast<int>(b) < MOUSE_BUTTON_MAX;
    }
    bool IsFinite(const Maths::Vector2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
}

bool Mouse::ButtonDown(MouseButtons button) const {
    return IsButton(button) && buttons[static_cast<int>(button)];
}

bool Mouse::ButtonHeld(MouseButtons button) const {
    return IsButton(button) && buttons[static_cast<int>(button)] && holdButtons[static_cast<int>(button)];
}

bool Mouse::ButtonPressed(MouseButtons button) const {
    return IsButton(button) && buttons[static_cast<int>(button)] && !holdButtons[static_cast<int>(button)];
}

void Mouse::SetButtonState(MouseButtons button, bool down) {
    if (IsButton(button)) {
        buttons[static_cast<int>(button)] = down;
    }
}

Maths::Vector2 Mouse::Clamped(const Vector2& pos) const {
    if (!hasBounds) {
        return pos;
    }
    return {Maths::Clamp(pos.x, 0.0f, bounds.x), Maths::Clamp(pos.y, 0.0f, bounds.y)};
}

void Mouse::SetAbsolutePosition(const Vector2& pos) {
    if (IsFinite(pos)) {
        absolutePosition = Clamped(pos);
    }
}

void Mouse::SetAbsolutePositionBounds(const Vector2& newBounds) {
    if (!IsFinite(newBounds) || newBounds.x < 0.0f || newBounds.y < 0.0f) {
        return;
    }
    bounds = newBounds;
    hasBounds = true;
    absolutePosition = Clamped(absolutePosition);
}

void Mouse::AddMotion(const Vector2& rawDelta) {
    if (!IsFinite(rawDelta)) {
        return;
    }
    relativePosition = relativePosition + rawDelta * sensitivity;
    const Vector2 moved = absolutePosition + rawDelta;
    if (IsFinite(moved)) {
        absolutePosition = Clamped(moved);
    }
}

void Mouse::AddWheelMovement(int notches) {
    // Saturating: the sum of two ints may not fit one.
    const long long sum = static_cast<long long>(frameWheel) + notches;
    frameWheel = static_cast<int>(std::clamp<long long>(sum, INT_MIN, INT_MAX));
}

void Mouse::SetSensitivity(float amount) {
    if (std::isfinite(amount) && amount >= 0.0f) {
        sensitivity = amount;
    }
}

void Mouse::UpdateFrameState() {
    holdButtons = buttons;
    relativePosition = Vector2();
    frameWheel = 0;
}

void Mouse::ReleaseAll() {
    buttons.fill(false);
}
