#pragma once
// Names and messages made safe for where they go. Input names (objects, files, expect lines) may
// hold any bytes; a terminal must not receive control sequences, and an XML 1.0 file that says
// UTF-8 must hold only UTF-8 characters XML allows. Escapes are visible text: \x1b, \xff, \u0085.
#include <string>
#include <string_view>

namespace NCL::CSC8503 {
    // True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
    bool IsValidUtf8(std::string_view text);
    // For a terminal: C0 controls other than newline and tab, and DEL, as \xHH; C1 controls
    // (U+0080..U+009F) as \uHHHH; each byte of malformed UTF-8 as \xHH; the rest unchanged.
    std::string TerminalText(std::string_view text);
    // For XML 1.0 text or an attribute (markup is the XML writer's): characters XML 1.0 forbids
    // (C0 controls other than tab, newline and carriage return; U+FFFE, U+FFFF) as \xHH or
    // \uHHHH, each byte of malformed UTF-8 as \xHH; the result is valid UTF-8.
    std::string XmlText(std::string_view text);
}
