#pragma once
// The keys the tutorial framework names. Values are the Win32 virtual-key codes NCL's
// KeyboardKeys uses, so code written against the tutorial reads and behaves the same here.
// Every value is below KEYBOARD_MAX; MAXVALUE is not a key.
#include <cstdint>

namespace NCL {
    enum class KeyboardKeys : std::uint8_t {
        BACK     = 0x08,   // Backspace
        TAB      = 0x09,
        RETURN   = 0x0D,   // Enter
        SHIFT    = 0x10,
        CONTROL  = 0x11,
        MENU     = 0x12,   // Alt
        PAUSE    = 0x13,
        CAPITAL  = 0x14,   // Caps Lock
        ESCAPE   = 0x1B,
        SPACE    = 0x20,
        PRIOR    = 0x21,   // Page Up
        NEXT     = 0x22,   // Page Down
        END      = 0x23,
        HOME     = 0x24,
        LEFT     = 0x25,
        UP       = 0x26,
        RIGHT    = 0x27,
        DOWN     = 0x28,
        INSERT   = 0x2D,
        DELETE   = 0x2E,
        // The number row, above the letters.
        NUM0 = 0x30, NUM1, NUM2, NUM3, NUM4, NUM5, NUM6, NUM7, NUM8, NUM9,
        A = 0x41, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
        NUMPAD0 = 0x60, NUMPAD1, NUMPAD2, NUMPAD3, NUMPAD4, NUMPAD5, NUMPAD6, NUMPAD7, NUMPAD8, NUMPAD9,
        MULTIPLY = 0x6A,   // numeric keypad *
        ADD      = 0x6B,   // numeric keypad +
        SUBTRACT = 0x6D,   // numeric keypad -
        DECIMAL  = 0x6E,   // numeric keypad .
        DIVIDE   = 0x6F,   // numeric keypad /
        F1 = 0x70, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11, F12,
        LSHIFT   = 0xA0,
        RSHIFT   = 0xA1,
        LCONTROL = 0xA2,
        RCONTROL = 0xA3,
        PLUS     = 0xBB,   // main keyboard = / +
        COMMA    = 0xBC,
        MINUS    = 0xBD,   // main keyboard - / _
        PERIOD   = 0xBE,
        MAXVALUE = 0xFF
    };

    // Size of a per-key state array: every KeyboardKeys value is a valid index below it.
    constexpr int KEYBOARD_MAX = 256;
}
