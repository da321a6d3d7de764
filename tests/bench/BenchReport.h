#pragma once
// raycast-bench's results and how they are printed: the engines (the rows), what each measured,
// the agreement pairs, the table for each scene size and the summary.
#include "Agreement.h"
#include "Engines.h"

#include <cstddef>
#include <string>
#include <vector>

namespace RaycastBench {
    // Ours runs the query path the CPU's best (RayQueryPath.h); OursAVX2 and OursBaseline force
    // the others on the same world (rows left out when they are the best or not available).
    // Embree: today's triangles + point spheres row, then the user-geometry engine (one analytic
    // primitive per object) at medium and high quality, per ray and in 8- and 16-ray packets.
    enum EngineId {
        Exhaustive, Ours, OursAVX2, OursBaseline, Batch1, Batch2, Bullet, Embree,
        UserMedium, UserHigh, UserMedium8, UserHigh8, UserMedium16, UserHigh16, EngineCount
    };
    extern const char* const engineNames[EngineCount];
    inline bool IsUser(int e) { return e >= UserMedium; }
    // The engine object a row runs on: the packet rows share the rtcIntersect1 row's scene.
    inline int BuildOf(int e) { return IsUser(e) ? UserMedium + (e - UserMedium) % 2 : e; }
    inline EmbreeCast CastOf(int e) {
        return e >= UserMedium16 ? EmbreeCast::Packet16 : e >= UserMedium8 ? EmbreeCast::Packet8 : EmbreeCast::Single;
    }

    // One engine on one set of rays, over the timed repeats.
    struct Timing {
        bool run = false;
        std::size_t rays = 0;
        double nsPerRay = 0.0;     // median over the repeats, wall clock
        double minNsPerRay = 0.0;  // fastest repeat, wall clock
        double cpuNsPerRay = 0.0;  // median over the repeats, CPU time of the process (every thread)
        bool cut = false;          // ray count reduced by --budget
    };

    struct EngineRun {
        bool available = false;
        BuildStats build;
        Timing timing[2];  // rays whose origin is outside every object: incoherent, coherent
        Timing inside[2];  // rays whose origin is inside an object, timed apart: incoherent, coherent
        Answers answers[2];
    };

    inline constexpr int PairCount = 14;
    extern const char* const pairNames[PairCount];
    extern const EngineId pairs[PairCount][2];
    // Pairs that must agree exactly: same object and bit-equal distance on every ray.
    inline bool MustBeIdentical(int p) { return p == 0 || p >= 4; }

    struct SizeResult {
        std::size_t n = 0;
        EngineRun runs[EngineCount];
        Agreement agree[PairCount][2];  // pairs above, by ray set
        std::size_t insideRays[2] = {0, 0};
        std::vector<char> inside[2];  // per ray: its origin is inside an object
        std::size_t rayCount[2] = {0, 0};
        bool counted = false;               // --counts: the work per ray below was measured
        RayCounts counts[EngineCount][2];   // by engine and ray set, on the rays timed (origin outside)
    };

    std::string Fixed(double v, int digits);
    std::string Thousands(std::size_t n);
    // "median (min M, CPU C)" in ns per ray, with the ray count where it is not `allRays`.
    std::string NsCell(const Timing& t, std::size_t allRays);
    void PrintSize(const SizeResult& r);
    void PrintSummary(const std::vector<SizeResult>& results);
    // The work per ray of --counts (BenchCounts.cpp): nodes, leaf blocks and shape tests per size.
    void PrintCounts(const std::vector<SizeResult>& results);
}
