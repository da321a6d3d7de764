#include "ScriptLexer.h"

#include <cfloat>
#include <charconv>
#include <cmath>

using namespace NCL::CSC8503;

namespace {
    bool IsBlank(char c) { return c == ' ' || c == '\t'; }

    // from_chars rejects a leading '+'; accept one in front of a digit or '.'.
    std::string_view StripPlus(std::string_view t) {
        if (t.size() >= 2 && t[0] == '+' && (t[1] == '.' || (t[1] >= '0' && t[1] <= '9'))) {
            t.remove_prefix(1);
        }
        return t;
    }

    bool LooksLikeNonFinite(std::string_view t) {
        if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
            t.remove_prefix(1);
        }
        auto lower = [](std::string_view s) {
            std::string r(s);
            for (char& c : r) {
                if (c >= 'A' && c <= 'Z') {
                    c = static_cast<char>(c - 'A' + 'a');
                }
            }
            return r;
        };
        const std::string l = lower(t.substr(0, 9));
        return t.size() <= 9 && (l == "nan" || l == "inf" || l == "infinity");
    }
}

void NCL::CSC8503::TokenizeLine(std::string_view line, std::vector<ScriptToken>& tokens) {
    tokens.clear();
    std::size_t i = 0;
    while (i < line.size()) {
        if (IsBlank(line[i])) {
            ++i;
            continue;
        }
        if (line[i] == '#') {
            break;
        }
        const std::size_t start = i;
        while (i < line.size() && !IsBlank(line[i]) && line[i] != '#') {
            ++i;
        }
        tokens.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
}

NumberStatus NCL::CSC8503::ParseFloatToken(std::string_view token, float& out) {
    if (LooksLikeNonFinite(token)) {
        return NumberStatus::NotFinite;
    }
    const std::string_view t = StripPlus(token);
    double value = 0.0;
    const char* end = t.data() + t.size();
    const auto [ptr, ec] = std::from_chars(t.data(), end, value, std::chars_format::general);
    if (t.empty() || ptr != end || ec == std::errc::invalid_argument) {
        return NumberStatus::NotANumber;
    }
    if (ec == std::errc::result_out_of_range) {
        // Overflow or underflow of double; only overflow is an error for a float.
        const bool tiny = [&] {
            for (const char* p = t.data(); p != end; ++p) {
                if (*p == 'e' || *p == 'E') {
                    return p + 1 != end && p[1] == '-';
                }
            }
            return false;
        }();
        if (!tiny) {
            return NumberStatus::OutOfRange;
        }
        value = 0.0;
    }
    if (!std::isfinite(value)) {
        return NumberStatus::NotFinite;
    }
    if (std::fabs(value) > static_cast<double>(FLT_MAX)) {
        return NumberStatus::OutOfRange;
    }
    out = static_cast<float>(value);
    return NumberStatus::Ok;
}

NumberStatus NCL::CSC8503::ParseIntegerToken(std::string_view token, std::int64_t& out) {
    const std::string_view t = StripPlus(token);
    std::int64_t value = 0;
    const char* end = t.data() + t.size();
    const auto [ptr, ec] = std::from_chars(t.data(), end, value);
    if (!t.empty() && ptr == end && ec == std::errc()) {
        out = value;
        return NumberStatus::Ok;
    }
    if (!t.empty() && ptr == end && ec == std::errc::result_out_of_range) {
        return NumberStatus::OutOfRange;
    }
    float asFloat = 0.0f;
    const NumberStatus f = ParseFloatToken(token, asFloat);
    if (f == NumberStatus::Ok) {
        return NumberStatus::NotWhole;
    }
    return f;
}

std::string NCL::CSC8503::QuoteToken(std::string_view token) {
    constexpr std::size_t maxShown = 40;
    if (token.size() <= maxShown) {
        return "'" + std::string(token) + "'";
    }
    std::size_t cut = maxShown;
    while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0u) == 0x80u) {
        --cut;   // do not split a UTF-8 sequence
    }
    return "'" + std::string(token.substr(0, cut)) + "...'";
}
