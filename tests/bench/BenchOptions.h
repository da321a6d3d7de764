#pragma once
// raycast-bench's command line: what to run and how (see --help).
#include "Engines.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace RaycastBench {
    struct Options {
        std::vector<std::size_t> sizes{100, 1000, 10000, 100000, 1000000};
        std::size_t incoherentRays = 200000;
        int width = 1280;
        int height = 720;
        int repeats = 3;
        double budgetSeconds = 30.0;  // most one timed pass of one engine may take before it is cut
        EmbreeQuality embreeQuality = EmbreeQuality::Medium;
        bool bulletOptimise = true;
        bool bulletGjk = false;
        bool quick = false;
        bool counts = false;  // after the timed passes, count each engine's work per ray (BenchCounts.cpp)
        int showMismatches = 0;  // print this many disagreeing rays per pair and ray set
        bool skipExhaustive = false, skipBatch = false, skipBullet = false, skipEmbree = false;
        bool skipEmbreeUser = false;  // the user-geometry rows (medium, high; rtcIntersect1, 8, 16)
        bool skipMesh = false;        // the triangle-mesh scenes (MeshBench.cpp)
        bool skipPaths = false;       // the forced query-path rows (avx2, baseline)
        bool embreeTiles = true;      // camera packets as screen tiles (4x2, 4x4), else consecutive row pixels
        std::string batchInterleave = "auto";  // auto, always or never (NCL::CSC8503::BatchInterleave)
        std::size_t meshTriangles = 262144;  // the generated mesh's triangle count (about)
        std::uint64_t seed = 0x5EED0005ull;
        std::string commandLine;
    };

    // Parses argv; prints --help or the error (naming the option and the value) and returns
    // nothing when the run should not go on.
    std::optional<Options> ParseOptions(int argc, char** argv);
}
