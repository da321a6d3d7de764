#include "InputNames.h"

#include <array>

using namespace NCL;

namespace {
    struct KeyEntry {
        std::string_view name;
        KeyboardKeys key;
    };

    constexpr KeyEntry keyTable[] = {
        {"BACK", KeyboardKeys::BACK}, {"TAB", KeyboardKeys::TAB}, {"RETURN", KeyboardKeys::RETURN},
        {"SHIFT", KeyboardKeys::SHIFT}, {"CONTROL", KeyboardKeys::CONTROL},
        {"MENU", KeyboardKeys::MENU}, {"PAUSE", KeyboardKeys::PAUSE},
        {"CAPITAL", KeyboardKeys::CAPITAL}, {"ESCAPE", KeyboardKeys::ESCAPE},
        {"SPACE", KeyboardKeys::SPACE}, {"PRIOR", KeyboardKeys::PRIOR},
        {"NEXT", KeyboardKeys::NEXT}, {"END", KeyboardKeys::END}, {"HOME", KeyboardKeys::HOME},
        {"LEFT", KeyboardKeys::LEFT}, {"UP", KeyboardKeys::UP}, {"RIGHT", KeyboardKeys::RIGHT},
        {"DOWN", KeyboardKeys::DOWN}, {"INSERT", KeyboardKeys::INSERT},
        {"DELETE", KeyboardKeys::DELETE}, {"NUM0", KeyboardKeys::NUM0},
        {"NUM1", KeyboardKeys::NUM1}, {"NUM2", KeyboardKeys::NUM2}, {"NUM3", KeyboardKeys::NUM3},
        {"NUM4", KeyboardKeys::NUM4}, {"NUM5", KeyboardKeys::NUM5}, {"NUM6", KeyboardKeys::NUM6},
        {"NUM7", KeyboardKeys::NUM7}, {"NUM8", KeyboardKeys::NUM8}, {"NUM9", KeyboardKeys::NUM9},
        {"A", KeyboardKeys::A}, {"B", KeyboardKeys::B}, {"C", KeyboardKeys::C},
        {"D", KeyboardKeys::D}, {"E", KeyboardKeys::E}, {"F", KeyboardKeys::F},
        {"G", KeyboardKeys::G}, {"H", KeyboardKeys::H}, {"I", KeyboardKeys::I},
        {"J", KeyboardKeys::J}, {"K", KeyboardKeys::K}, {"L", KeyboardKeys::L},
        {"M", KeyboardKeys::M}, {"N", KeyboardKeys::N}, {"O", KeyboardKeys::O},
        {"P", KeyboardKeys::P}, {"Q", KeyboardKeys::Q}, {"R", KeyboardKeys::R},
        {"S", KeyboardKeys::S}, {"T", KeyboardKeys::T}, {"U", KeyboardKeys::U},
        {"V", KeyboardKeys::V}, {"W", KeyboardKeys::W}, {"X", KeyboardKeys::X},
        {"Y", KeyboardKeys::Y}, {"Z", KeyboardKeys::Z}, {"NUMPAD0", KeyboardKeys::NUMPAD0},
        {"NUMPAD1", KeyboardKeys::NUMPAD1}, {"NUMPAD2", KeyboardKeys::NUMPAD2},
        {"NUMPAD3", KeyboardKeys::NUMPAD3}, {"NUMPAD4", KeyboardKeys::NUMPAD4},
        {"NUMPAD5", KeyboardKeys::NUMPAD5}, {"NUMPAD6", KeyboardKeys::NUMPAD6},
        {"NUMPAD7", KeyboardKeys::NUMPAD7}, {"NUMPAD8", KeyboardKeys::NUMPAD8},
        {"NUMPAD9", KeyboardKeys::NUMPAD9}, {"MULTIPLY", KeyboardKeys::MULTIPLY},
        {"ADD", KeyboardKeys::ADD}, {"SUBTRACT", KeyboardKeys::SUBTRACT},
        {"DECIMAL", KeyboardKeys::DECIMAL}, {"DIVIDE", KeyboardKeys::DIVIDE},
        {"F1", KeyboardKeys::F1}, {"F2", KeyboardKeys::F2}, {"F3", KeyboardKeys::F3},
        {"F4", KeyboardKeys::F4}, {"F5", KeyboardKeys::F5}, {"F6", KeyboardKeys::F6},
        {"F7", KeyboardKeys::F7}, {"F8", KeyboardKeys::F8}, {"F9", KeyboardKeys::F9},
        {"F10", KeyboardKeys::F10}, {"F11", KeyboardKeys::F11}, {"F12", KeyboardKeys::F12},
        {"LSHIFT", KeyboardKeys::LSHIFT}, {"RSHIFT", KeyboardKeys::RSHIFT},
        {"LCONTROL", KeyboardKeys::LCONTROL}, {"RCONTROL", KeyboardKeys::RCONTROL},
        {"PLUS", KeyboardKeys::PLUS}, {"COMMA", KeyboardKeys::COMMA},
        {"MINUS", KeyboardKeys::MINUS}, {"PERIOD", KeyboardKeys::PERIOD},
    };

    constexpr std::string_view keyNames[] = {
        "BACK", "TAB", "RETURN", "SHIFT", "CONTROL", "MENU", "PAUSE", "CAPITAL", "ESCAPE", "SPACE",
        "PRIOR", "NEXT", "END", "HOME", "LEFT", "UP", "RIGHT", "DOWN", "INSERT", "DELETE", "NUM0",
        "NUM1", "NUM2", "NUM3", "NUM4", "NUM5", "NUM6", "NUM7", "NUM8", "NUM9", "A", "B", "C", "D",
        "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O", "P", "Q", "R", "S", "T", "U", "V",
        "W", "X", "Y", "Z", "NUMPAD0", "NUMPAD1", "NUMPAD2", "NUMPAD3", "NUMPAD4", "NUMPAD5",
        "NUMPAD6", "NUMPAD7", "NUMPAD8", "NUMPAD9", "MULTIPLY", "ADD", "SUBTRACT", "DECIMAL",
        "DIVIDE", "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12",
        "LSHIFT", "RSHIFT", "LCONTROL", "RCONTROL", "PLUS", "COMMA", "MINUS", "PERIOD",
    };

    static_assert(std::size(keyTable) == std::size(keyNames));

    constexpr KeyEntry keyAliases[] = {
        {"ENTER", KeyboardKeys::RETURN}, {"ESC", KeyboardKeys::ESCAPE},
        {"CTRL", KeyboardKeys::CONTROL}, {"ALT", KeyboardKeys::MENU},
        {"BACKSPACE", KeyboardKeys::BACK}, {"PAGEUP", KeyboardKeys::PRIOR},
        {"PAGEDOWN", KeyboardKeys::NEXT}, {"CAPSLOCK", KeyboardKeys::CAPITAL},
    };

    constexpr std::string_view buttonNames[] = {"LEFT", "RIGHT", "MIDDLE", "FOUR", "FIVE"};

    static_assert(std::size(buttonNames) == MOUSE_BUTTON_MAX);

    constexpr char ToUpper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }
}

bool NCL::EqualsIgnoreCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (ToUpper(a[i]) != ToUpper(b[i])) {
            return false;
        }
    }
    return true;
}

std::optional<KeyboardKeys> NCL::KeyboardKeyFromName(std::string_view name) {
    for (const KeyEntry& e : keyTable) {
        if (EqualsIgnoreCase(e.name, name)) {
            return e.key;
        }
    }
    for (const KeyEntry& e : keyAliases) {
        if (EqualsIgnoreCase(e.name, name)) {
            return e.key;
        }
    }
    return std::nullopt;
}

std::string_view NCL::KeyboardKeyName(KeyboardKeys key) {
    for (const KeyEntry& e : keyTable) {
        if (e.key == key) {
            return e.name;
        }
    }
    return {};
}

std::span<const std::string_view> NCL::KeyboardKeyNames() {
    return keyNames;
}

std::optional<MouseButtons> NCL::MouseButtonFromName(std::string_view name) {
    for (int i = 0; i < MOUSE_BUTTON_MAX; ++i) {
        if (EqualsIgnoreCase(buttonNames[i], name)) {
            return static_cast<MouseButtons>(i);
        }
    }
    return std::nullopt;
}

std::string_view NCL::MouseButtonName(MouseButtons button) {
    const int i = static_cast<int>(button);
    return (i >= 0 && i < MOUSE_BUTTON_MAX) ? buttonNames[i] : std::string_view{};
}

std::span<const std::string_view> NCL::MouseButtonNames() {
    return buttonNames;
}
