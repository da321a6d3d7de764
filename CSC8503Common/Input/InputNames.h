#pragma once
// Key and button names: the enumerators' names ("Q", "NUM7", "LEFT"), upper case. Lookups ignore
// ASCII case and accept ENTER, ESC, CTRL, ALT, BACKSPACE, PAGEUP, PAGEDOWN and CAPSLOCK.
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
