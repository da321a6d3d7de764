// raycast-bench --counts: the work each engine does per ray beside its time, on the same rays.
#include "BenchReport.h"
#include "BenchScene.h"

#include <cstdio>
#include <string>

namespace RaycastBench {
    namespace {
        std::string PerRay(double total, std::size_t rays) {
            return total >= 0 && rays ? Fixed(total / static_cast<double>(rays), 2) : std::string("n/a");
        }
        std::string Ns(const Timing& t) {
            return t.run && t.rays ? Fixed(t.nsPerRay, t.nsPerRay < 100 ? 1 : 0) : std::string("n/a");
        }
    }

    void PrintCounts(const std::vector<SizeResult>& results) {
        std::printf("\n## Work per ray (--counts)\n\n"
                    "Per ray, on the rays each engine was timed on (origin outside every object), counted after the "
                    "timed passes. Ours: RaycastClosest on the path above through WorldBVH::ClosestCounted (the same "
                    "walk), nodes whose eight child boxes were tested, leaf blocks whose four primitive boxes were "
                    "tested, primitives whose box the ray passed, and the shape tests run. Embree user geometry: "
                    "its intersect callbacks, one per ray a callback is called with (a counting callback, the same "
                    "build rebuilt); Embree 3 exposes no traversal counters outside a build with "
                    "EMBREE_STAT_COUNTERS, so its nodes and leaves are left out, and it tests no primitive box before the "
                    "callback (a leaf's primitives each get one). Ours batch (camera rays, in RaycastPixels' order): "
                    "through WorldBVH::ClosestTileCounted, a 64-ray tile's nodes and leaf blocks counted once and "
                    "shared by its rays, boxes passed and shape tests per ray (runs that are no tile counted as "
                    "single rays).\n\n");
        for (int set = 0; set < 2; ++set) {
            std::printf("%s:\n\n", set == 0 ? "Incoherent rays" : "Camera rays (Embree packets in 4x2 / 4x4 tiles)");
            std::printf("| objects | ours ns/ray | ours nodes | ours leaf blocks | ours boxes passed | ours shape tests "
                        "| Embree user medium: ns/ray, shape tests | high | medium, 8-ray packets | high, 8-ray "
                        "| medium, 16-ray | high, 16-ray |%s\n",
                        set == 1 ? " ours batch, 1 thread: ns/ray, nodes, leaf blocks, boxes passed, shape tests |" : "");
            std::printf("|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|%s\n", set == 1 ? "--:|" : "");
            for (const SizeResult& r : results) {
                if (!r.counted) {
                    continue;
                }
                const RayCounts& o = r.counts[Ours][set];
                std::printf("| %s | %s | %s | %s | %s | %s", CountName(r.n).c_str(), Ns(r.runs[Ours].timing[set]).c_str(),
                            PerRay(o.nodes, o.rays).c_str(), PerRay(o.leaves, o.rays).c_str(),
                            PerRay(o.boxPassed, o.rays).c_str(), PerRay(o.shapeTests, o.rays).c_str());
                for (const int e : {static_cast<int>(UserMedium), static_cast<int>(UserHigh), static_cast<int>(UserMedium8),
                                    static_cast<int>(UserHigh8), static_cast<int>(UserMedium16), static_cast<int>(UserHigh16)}) {
                    const RayCounts& c = r.counts[e][set];
                    std::printf(" | %s, %s", Ns(r.runs[e].timing[set]).c_str(), PerRay(c.shapeTests, c.rays).c_str());
                }
                if (set == 1) {
                    const RayCounts& b = r.counts[Batch1][set];
                    std::printf(" | %s, %s, %s, %s, %s", Ns(r.runs[Batch1].timing[set]).c_str(), PerRay(b.nodes, b.rays).c_str(),
                                PerRay(b.leaves, b.rays).c_str(), PerRay(b.boxPassed, b.rays).c_str(),
                                PerRay(b.shapeTests, b.rays).c_str());
                }
                std::printf(" |\n");
            }
            std::printf("\n");
        }
    }
}
