// raycast-bench's closing summary: the README's three tables (incoherent rays, camera rays,
// build and memory) with every engine's figures, and the world query's targets, each from this run.
#include "BenchReport.h"
#include "BenchScene.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

namespace RaycastBench {
    namespace {
        std::string Ns(const Timing& t) {
            return t.run && t.rays ? Fixed(t.nsPerRay, t.nsPerRay < 100 ? 1 : 0) : std::string("n/a");
        }
        // other / ours: how many times ours' throughput.
        std::optional<double> Speedup(const Timing& ours, const Timing& other) {
            if (!ours.run || !other.run || ours.rays == 0 || other.rays == 0 || !(ours.nsPerRay > 0)) {
                return std::nullopt;
            }
            return other.nsPerRay / ours.nsPerRay;
        }
        std::string X(std::optional<double> r) { return r ? Fixed(*r, *r < 0.1 ? 3 : 2) + "x" : "n/a"; }
        // The faster (lower ns) of two engines' timings on one ray set.
        const Timing& Faster(const SizeResult& r, int a, int b, int set) {
            const Timing& ta = r.runs[a].timing[set];
            const Timing& tb = r.runs[b].timing[set];
            if (!tb.run || tb.rays == 0) return ta;
            if (!ta.run || ta.rays == 0) return tb;
            return tb.nsPerRay < ta.nsPerRay ? tb : ta;
        }
        std::string Ms(const SizeResult& r, int e) { return r.runs[e].available ? Fixed(r.runs[e].build.buildMs, 1) : "n/a"; }
        std::string PerObject(const SizeResult& r, std::int64_t bytes) {
            return bytes >= 0 ? Fixed(static_cast<double>(bytes) / static_cast<double>(r.n), 0) : "n/a";
        }
        void Row(const char* what, const char* goal, const std::string& measured, std::optional<bool> pass) {
            std::printf("| %s | %s | %s | %s |\n", what, goal, measured.c_str(), !pass ? "n/a" : (*pass ? "met" : "MISSED"));
        }
    }

    void PrintSummary(const std::vector<SizeResult>& results) {
        std::printf("\n## Summary\n\nns per ray, median wall time of the repeats, rays starting outside every object; "
                    "ours = RaycastClosest on the CPU's best query path; x = how many times ours' throughput (the "
                    "batch rows' for the packet columns), below 1x the other is faster.\n\n");
        std::printf("Incoherent rays, one thread unless said:\n\n");
        std::printf("| objects | ours | avx2 path | baseline path | batch, 1 thread | batch, 2 threads | Embree user, medium "
                    "| Embree user, high | Embree triangles | Bullet | ours / Embree user (faster) | ours / Bullet |\n");
        std::printf("|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
        for (const SizeResult& r : results) {
            const auto& ru = r.runs;
            std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", CountName(r.n).c_str(),
                        Ns(ru[Ours].timing[0]).c_str(), Ns(ru[OursAVX2].timing[0]).c_str(), Ns(ru[OursBaseline].timing[0]).c_str(),
                        Ns(ru[Batch1].timing[0]).c_str(), Ns(ru[Batch2].timing[0]).c_str(), Ns(ru[UserMedium].timing[0]).c_str(),
                        Ns(ru[UserHigh].timing[0]).c_str(), Ns(ru[Embree].timing[0]).c_str(), Ns(ru[Bullet].timing[0]).c_str(),
                        X(Speedup(ru[Ours].timing[0], Faster(r, UserMedium, UserHigh, 0))).c_str(),
                        X(Speedup(ru[Ours].timing[0], ru[Bullet].timing[0])).c_str());
        }
        std::printf("\nCamera rays (primary rays of the camera, one per pixel), one thread unless said:\n\n");
        std::printf("| objects | ours | batch, 1 thread (64-ray tiles) | batch, 2 threads | Embree user, rtcIntersect1 "
                    "(faster quality) | Embree user, 8-ray packets | Embree user, 16-ray packets | Embree triangles | Bullet "
                    "| ours / Embree user rtcIntersect1 | batch / Embree 8-ray | batch / Embree 16-ray |\n");
        std::printf("|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
        for (const SizeResult& r : results) {
            const auto& ru = r.runs;
            const Timing& e1 = Faster(r, UserMedium, UserHigh, 1);
            const Timing& e8 = Faster(r, UserMedium8, UserHigh8, 1);
            const Timing& e16 = Faster(r, UserMedium16, UserHigh16, 1);
            std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", CountName(r.n).c_str(),
                        Ns(ru[Ours].timing[1]).c_str(), Ns(ru[Batch1].timing[1]).c_str(), Ns(ru[Batch2].timing[1]).c_str(),
                        Ns(e1).c_str(), Ns(e8).c_str(), Ns(e16).c_str(), Ns(ru[Embree].timing[1]).c_str(),
                        Ns(ru[Bullet].timing[1]).c_str(), X(Speedup(ru[Ours].timing[1], e1)).c_str(),
                        X(Speedup(ru[Batch1].timing[1], e8)).c_str(), X(Speedup(ru[Batch1].timing[1], e16)).c_str());
        }
        std::printf("\nBuild and memory (index bytes per object; ours' tree and its shape records apart, by the "
                    "structure's own count):\n\n");
        std::printf("| objects | ours build ms | Embree user build ms, medium / high | Embree triangles build ms | Bullet build ms "
                    "| ours B/object: tree + records = total | Embree user B/object | Embree triangles B/object | Bullet B/object |\n");
        std::printf("|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
        for (const SizeResult& r : results) {
            const auto& ru = r.runs;
            const BuildStats& ob = ru[Ours].build;
            const std::string ours = ob.reportedBytes >= 0 && ob.reportedTreeBytes >= 0
                ? PerObject(r, ob.reportedTreeBytes) + " + " + PerObject(r, ob.reportedBytes - ob.reportedTreeBytes) + " = " +
                      PerObject(r, ob.reportedBytes)
                : PerObject(r, ob.accelBytes);
            auto bytes = [&](int e) { return ru[e].available ? PerObject(r, ru[e].build.accelBytes) : std::string("n/a"); };
            std::printf("| %s | %s | %s / %s | %s | %s | %s | %s | %s | %s |\n", CountName(r.n).c_str(), Ms(r, Ours).c_str(),
                        Ms(r, UserMedium).c_str(), Ms(r, UserHigh).c_str(), Ms(r, Embree).c_str(), Ms(r, Bullet).c_str(),
                        ours.c_str(), bytes(UserMedium).c_str(), bytes(Embree).c_str(), bytes(Bullet).c_str());
        }

        std::printf("\n## Targets (one thread unless said, ratios from this run)\n\n");
        std::printf("| target | goal | measured | result |\n|---|---|--:|---|\n");
        auto atLeast = [](std::optional<double> x, double goal) { return x ? std::optional<bool>(*x >= goal) : std::nullopt; };
        for (const SizeResult& r : results) {
            const auto& ru = r.runs;
            const std::string n = CountName(r.n);
            const auto user = Speedup(ru[Ours].timing[0], Faster(r, UserMedium, UserHigh, 0));
            const double goal = r.n == 100000 || r.n == 1000000 ? 2.0 : 1.0;
            const std::string incoherent = n + ", incoherent, vs Embree user geometry";
            Row(incoherent.c_str(), goal == 2.0 ? ">= 2x" : ">= 1x", X(user), atLeast(user, goal));
            if (r.n <= 1000) {
                const auto cam = Speedup(ru[Batch1].timing[1], Faster(r, UserMedium8, UserHigh8, 1));
                const auto cam16 = Speedup(ru[Batch1].timing[1], Faster(r, UserMedium16, UserHigh16, 1));
                const std::string what = n + ", camera rays, batch vs Embree 8- and 16-ray packets";
                Row(what.c_str(), ">= 1x", X(cam) + " / " + X(cam16),
                    cam && cam16 ? std::optional<bool>(*cam >= 1.0 && *cam16 >= 1.0) : std::nullopt);
                const bool built = ru[UserMedium].available && ru[UserHigh].available;
                const double fastest = std::min(ru[UserMedium].build.buildMs, ru[UserHigh].build.buildMs);
                const std::string b = n + ", build, vs Embree user geometry";
                Row(b.c_str(), "no slower", Fixed(ru[Ours].build.buildMs, 1) + " ms (Embree " + Fixed(fastest, 1) + ")",
                    built ? std::optional<bool>(ru[Ours].build.buildMs <= fastest) : std::nullopt);
            }
            if (r.n == 100000) {
                const auto bullet = Speedup(ru[Ours].timing[0], ru[Bullet].timing[0]);
                Row("100k, incoherent, vs Bullet", ">= 30x", X(bullet), atLeast(bullet, 30.0));
                const auto cam = Speedup(ru[Batch1].timing[1], Faster(r, UserMedium8, UserHigh8, 1));
                const auto cam16 = Speedup(ru[Batch1].timing[1], Faster(r, UserMedium16, UserHigh16, 1));
                Row("100k, camera rays, batch vs Embree 8- and 16-ray packets", ">= 2x", X(cam) + " / " + X(cam16),
                    cam && cam16 ? std::optional<bool>(*cam >= 2.0 && *cam16 >= 2.0) : std::nullopt);
                const BuildStats& ob = ru[Ours].build;
                Row("100k, build", "<= 15 ms", Fixed(ob.buildMs, 1) + " ms", std::optional<bool>(ob.buildMs <= 15.0));
                const double total = static_cast<double>(ob.reportedBytes) / 1e5;
                Row("100k, index incl. shape records", "<= 64 B/object", Fixed(total, 1) + " B", ob.reportedBytes >= 0 ? std::optional<bool>(total <= 64.0) : std::nullopt);
                const Timing& b1 = ru[Batch1].timing[0];
                const Timing& b2 = ru[Batch2].timing[0];
                const auto threads = Speedup(b2, b1);
                Row("100k, batch on 2 threads vs 1", ">= 1.8x", X(threads), atLeast(threads, 1.8));
            }
        }
    }
}
