#pragma once
// Names for keys and mouse buttons, as the tutorial spells them: the enumerator names of
// KeyboardKeys ("Q", "F1", "UP", "NUM7", "NUMPAD7", "SHIFT", "SPACE") and MouseButtons
// ("LEFT", "RIGHT", "MIDDLE", "FOUR", "FIVE"). Lookups ignore ASCII case; the names returned
// are the canonical upper-case ones. A few common aliases are accepted by the lookups:
// ENTER = RETURN, ESC = ESCAPE, CTRL = CONTROL, ALT = MENU, BACKSPACE = BACK,
// PAGEUP = PRIOR, PAGEDOWN = NEXT, CAPSLOCK = CAPITAL.
#include "KeyboardKeys.h"
#include "Mouse.h"

#include <optional>
#include <span>
#include <string_view>

namespace NCL {
    // The key with this name or alias, or nullopt. "7" is not a key: the number row is NUM7.
    std::optional<KeyboardKeys> KeyboardKeyFromName(std::string_view name);

    // Canonical name of a key; "" for MAXVALUE or a value that names no key.
    std::string_view KeyboardKeyName(KeyboardKeys key);

    // Every canonical key name, in enum order (for listings and "did you mean" suggestions).
    std::span<const std::string_view> KeyboardKeyNames();

    // The button with this name (MAXVAL is not one), or nullopt.
    std::optional<MouseButtons> MouseButtonFromName(std::string_view name);

    // Canonical name of a button; "" for MAXVAL or a value that names no button.
    std::string_view MouseButtonName(MouseButtons button);

    // Every canonical button name, in enum order.
    std::span<const std::string_view> MouseButtonNames();

    // ASCII case-insensitive equality.
    bool EqualsIgnoreCase(std::string_view a, std::string_view b);
}
