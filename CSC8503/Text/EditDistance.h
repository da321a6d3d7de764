#pragma once
// Edit distance for "did you mean" suggestions in script errors.
#include <optional>
#include <span>
#include <string_view>

namespace NCL::CSC8503 {
    // Optimal-string-alignment distance (Levenshtein plus swaps of two adjacent characters,
    // each edit costing 1), comparing ASCII letters without regard to case. O(|a| * |b|)
    // time; both strings are expected to be short (callers cap them, see ClosestName).
    int EditDistance(std::string_view a, std::string_view b);

    // The candidate nearest to `word` when it is close enough to be a likely typo: distance at
    // most 1 for words of up to 4 characters, at most 2 for longer ones, and less than the
    // word's length (so "x" suggests nothing). Ties go to the earlier candidate. Words longer
    // than 64 characters get no suggestion. nullopt when nothing is close, or on an exact
    // (case-insensitive) match, which is not a typo.
    std::optional<std::string_view> ClosestName(std::string_view word,
                                                std::span<const std::string_view> candidates);
}
