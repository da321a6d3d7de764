#pragma once
// Whether two engines agree on each ray's closest object, and why not where they differ.
#include "BenchScene.h"

#include <cstddef>
#include <span>
#include <vector>

namespace RaycastBench {
    struct Answers {
        std::vector<int> object;  // scene index, -1 miss, -2 not cast
        std::vector<float> t;
    };

    struct Agreement {
        std::size_t compared = 0;     // rays cast by both, origin not inside any object
        std::size_t same = 0;         // same closest object (or both miss)
        std::size_t identical = 0;    // same object and bit-identical distance
        std::size_t nearTies = 0;     // both hit, different objects, distances within TieTolerance
        std::size_t grazing = 0;      // the nearer answer is an object the ray only touches
        std::size_t edges = 0;        // the nearer answer is a box entered at one of its edges
        std::size_t nearOrigin = 0;   // the nearer answer is hit within 0.05 of the ray's origin
        std::size_t excludedInside = 0;
        std::size_t Differ() const { return compared - same; }
        std::size_t Unexplained() const { return Differ() - nearTies - grazing - edges - nearOrigin; }
        double Percent() const { return compared ? 100.0 * static_cast<double>(same) / static_cast<double>(compared) : 0.0; }
    };

    // Compares a and b over the rays both answered, leaving out rays whose origin is inside an
    // object (inside[i] != 0). Each difference is classified (near tie, grazing, edge, near origin)
    // with the tolerances in Agreement.cpp; the first `show` of them are printed to stderr, each
    // line starting with `what`.
    Agreement Compare(const Answers& a, const Answers& b, const std::vector<char>& inside, std::span<const Ray> rays,
                      std::span<const SceneObject> objects, int show, const char* what);
}
