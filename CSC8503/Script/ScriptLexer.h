#pragma once
// The lexical layer of the script language: tokens and numbers. No knowledge of commands.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace NCL::CSC8503 {
    struct ScriptToken {
        std::string_view text;   // never empty; a view into the line
        int column = 0;          // 1-based byte column of its first character
    };

    // Splits one line (no newline, no '\r') into tokens separated by spaces and tabs. A '#'
    // starts a comment that runs to the end of the line, wherever it appears. `tokens` is
    // cleared first (reuse it across lines to avoid allocating).
    void TokenizeLine(std::string_view line, std::vector<ScriptToken>& tokens);

    enum class NumberStatus {
        Ok,
        NotANumber,   // not a decimal number at all, or trailing junk ("12abc", "0x10", "")
        NotFinite,    // "nan", "inf", "infinity" in any case and sign
        OutOfRange,   // beyond float range (floats) or beyond int64 (integers)
        NotWhole      // integers only: a valid number with a fraction or exponent ("1.5", "1e3")
    };

    // Decimal floating point, with an optional leading '+' or '-' and an exponent. On Ok,
    // `out` is the nearest float; a value too small for a float rounds toward zero. On any
    // other status `out` is untouched.
    NumberStatus ParseFloatToken(std::string_view token, float& out);

    // Decimal integer with an optional leading '+' or '-'. On any status but Ok `out` is
    // untouched.
    NumberStatus ParseIntegerToken(std::string_view token, std::int64_t& out);

    // The token in single quotes for a message: 'clik'. Tokens longer than 40 bytes are cut,
    // at a character boundary, and end in "...".
    std::string QuoteToken(std::string_view token);
}
