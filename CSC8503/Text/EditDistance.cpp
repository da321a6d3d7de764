#include "EditDistance.h"

#include <algorithm>
#include <vector>

using namespace NCL::CSC8503;

namespace {
    char Fold(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }
}

int NCL::CSC8503::EditDistance(std::string_view a, std::string_view b) {
    // Three rolling rows of the dynamic-programming table (Wagner-Fischer with the
    // transposition case of Damerau's optimal string alignment).
    const std::size_t m = b.size();
    std::vector<int> twoBack(m + 1), prev(m + 1), cur(m + 1);
    for (std::size_t j = 0; j <= m; ++j) {
        prev[j] = static_cast<int>(j);
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= m; ++j) {
            const int cost = Fold(a[i - 1]) == Fold(b[j - 1]) ? 0 : 1;
            int best = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && Fold(a[i - 1]) == Fold(b[j - 2]) && Fold(a[i - 2]) == Fold(b[j - 1])) {
                best = std::min(best, twoBack[j - 2] + 1);
            }
            cur[j] = best;
        }
        std::swap(twoBack, prev);
        std::swap(prev, cur);
    }
    return prev[m];
}

std::optional<std::string_view> NCL::CSC8503::ClosestName(std::string_view word,
                                                          std::span<const std::string_view> candidates) {
    constexpr std::size_t maxWord = 64;
    if (word.empty() || word.size() > maxWord) {
        return std::nullopt;
    }
    const int limit = std::min(word.size() <= 4 ? 1 : 2, static_cast<int>(word.size()) - 1);
    std::optional<std::string_view> best;
    int bestDistance = limit + 1;
    for (std::string_view c : candidates) {
        const int d = EditDistance(word, c);
        if (d == 0) {
            return std::nullopt;
        }
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}
