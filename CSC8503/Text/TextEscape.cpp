#include "TextEscape.h"

#include <cstdint>
#include <cstdio>

namespace {
    // Length (1..4) of the well-formed UTF-8 sequence at `text[i]` with its code point, or 0.
    std::size_t Sequence(std::string_view text, std::size_t i, char32_t& code) {
        const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
        const unsigned char b = byte(i);
        if (b < 0x80) {
            code = b;
            return 1;
        }
        std::size_t length = 0;
        char32_t min = 0;
        if (b >= 0xC2 && b <= 0xDF) {
            length = 2, code = b & 0x1F, min = 0x80;
        } else if (b >= 0xE0 && b <= 0xEF) {
            length = 3, code = b & 0x0F, min = 0x800;
        } else if (b >= 0xF0 && b <= 0xF4) {
            length = 4, code = b & 0x07, min = 0x10000;
        } else {
            return 0;
        }
        if (i + length > text.size()) return 0;
        for (std::size_t k = 1; k < length; ++k) {
            if ((byte(i + k) & 0xC0) != 0x80) return 0;
            code = (code << 6) | (byte(i + k) & 0x3F);
        }
        if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
        return length;
    }

    void Hex(std::string& out, const char* format, unsigned value) {
        char text[12];
        std::snprintf(text, sizeof text, format, value);
        out += text;
    }

    template <typename Allowed>
    std::string Escaped(std::string_view text, Allowed allowed) {
        std::string out;
        out.reserve(text.size());
        for (std::size_t i = 0; i < text.size();) {
            char32_t code = 0;
            const std::size_t length = Sequence(text, i, code);
            if (length == 0) {
                Hex(out, "\\x%02x", static_cast<unsigned char>(text[i]));
                ++i;
                continue;
            }
            if (allowed(code)) {
                out.append(text.substr(i, length));
            } else {
                Hex(out, code < 0x80 ? "\\x%02x" : "\\u%04x", static_cast<unsigned>(code));
            }
            i += length;
        }
        return out;
    }
}

bool NCL::CSC8503::IsValidUtf8(std::string_view text) {
    for (std::size_t i = 0; i < text.size();) {
        char32_t code = 0;
        const std::size_t length = Sequence(text, i, code);
        if (length == 0) return false;
        i += length;
    }
    return true;
}

std::string NCL::CSC8503::TerminalText(std::string_view text) {
    return Escaped(text, [](char32_t c) {
        return c == '\n' || c == '\t' || (c >= 0x20 && c != 0x7F && !(c >= 0x80 && c <= 0x9F));
    });
}

std::string NCL::CSC8503::XmlText(std::string_view text) {
    return Escaped(text, [](char32_t c) {
        return c == '\t' || c == '\n' || c == '\r' || (c >= 0x20 && c != 0xFFFE && c != 0xFFFF);
    });
}
