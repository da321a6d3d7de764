// raycast-bench: GameWorld's closest-hit query against the tutorial's exhaustive loop, Bullet 3 and
// Embree 3, on the same deterministic scenes and the same rays, in one process (issue 5).
// `raycast-bench --help` lists the options; the README gives the command and the table.
#include "Agreement.h"
#include "AllocationCounter.h"
#include "BenchOptions.h"
#include "BenchScene.h"
#include "Engines.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace RaycastBench;

namespace {
    using Clock = std::chrono::steady_clock;


    // ---- What is run --------------------------------------------------------------------------

    // Embree: today's triangles + point spheres row, then the user-geometry engine (one analytic
    // primitive per object) at medium and high quality, per ray and in 8- and 16-ray packets.
    enum EngineId {
        Exhaustive, Ours, Batch1, Batch2, Bullet, Embree,
        UserMedium, UserHigh, UserMedium8, UserHigh8, UserMedium16, UserHigh16, EngineCount
    };
    const char* const engineNames[EngineCount] = {
        "exhaustive loop", "ours RaycastClosest", "ours batch, 1 thread", "ours batch, 2 threads", "Bullet",
        "Embree triangles + point spheres, rtcIntersect1",
        "Embree user geometry, medium, rtcIntersect1", "Embree user geometry, high, rtcIntersect1",
        "Embree user geometry, medium, rtcIntersect8", "Embree user geometry, high, rtcIntersect8",
        "Embree user geometry, medium, rtcIntersect16", "Embree user geometry, high, rtcIntersect16"};
    bool IsUser(int e) { return e >= UserMedium; }
    // The engine object a row runs on: the packet rows share the rtcIntersect1 row's scene.
    int BuildOf(int e) { return IsUser(e) ? UserMedium + (e - UserMedium) % 2 : e; }
    EmbreeCast CastOf(int e) {
        return e >= UserMedium16 ? EmbreeCast::Packet16 : e >= UserMedium8 ? EmbreeCast::Packet8 : EmbreeCast::Single;
    }

    // Ray counts by engine and scene size: every ray, except for the exhaustive loop (small scenes
    // only, a prefix of the incoherent rays and every k-th camera row) and Bullet at 1M.
    struct RayPlan {
        bool run = true;
        std::size_t incoherent = 0;  // prefix length; 0 = every ray
        int rowStride = 1;           // every rowStride-th camera row
    };
    RayPlan PlanFor(EngineId e, std::size_t n, const Options& o) {
        if (o.quick) {
            return {};
        }
        switch (e) {
            case Exhaustive:
                if (n <= 1000) return {true, 20000, 8};
                if (n <= 10000) return {true, 4000, 48};
                return {false, 0, 1};
            case Bullet:
                if (n <= 100000) return {true, 0, n <= 10000 ? 1 : 4};
                return {true, 20000, 16};
            default:
                return {};
        }
    }

    struct Timing {
        bool run = false;
        std::size_t rays = 0;
        double nsPerRay = 0.0;
        bool cut = false;  // ray count reduced by --budget
    };


    struct EngineRun {
        bool available = false;
        BuildStats build;
        Timing timing[2];    // incoherent, coherent
        Answers answers[2];
    };

    double Median(std::vector<double> v) {
        std::sort(v.begin(), v.end());
        const std::size_t m = v.size() / 2;
        return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
    }

    double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

    // Warm-up pass over up to 20k rays, a budget probe, then `repeats` timed passes.
    Timing TimeEngine(Engine& engine, RaySubset subset, bool incoherent, const CameraRays& camera, int rowStride,
                      const Options& o, Answers& answers, std::size_t totalRays) {
        Timing t;
        t.run = true;
        std::vector<RawHit> out(subset.rays.size());
        const std::size_t warm = std::min<std::size_t>(subset.rays.size(), 20000);
        auto t0 = Clock::now();
        engine.Cast(std::span<const Ray>(subset.rays.data(), warm), std::span<RawHit>(out.data(), warm));
        const double estimate = SecondsSince(t0) / static_cast<double>(std::max<std::size_t>(warm, 1)) *
                                static_cast<double>(subset.rays.size());
        if (estimate > o.budgetSeconds) {
            const double keep = o.budgetSeconds / estimate;
            if (incoherent) {
                subset = Prefix(subset.rays, std::max<std::size_t>(1000, static_cast<std::size_t>(keep * static_cast<double>(subset.rays.size()))));
            } else {
                subset = EveryNthRow(camera, static_cast<int>(std::ceil(rowStride / keep)));
            }
            out.resize(subset.rays.size());
            t.cut = true;
        }
        std::vector<double> ns;
        for (int r = 0; r < o.repeats; ++r) {
            t0 = Clock::now();
            engine.Cast(subset.rays, out);
            ns.push_back(SecondsSince(t0) * 1e9 / static_cast<double>(subset.rays.size()));
        }
        t.rays = subset.rays.size();
        t.nsPerRay = Median(ns);
        answers.object.assign(totalRays, -2);
        answers.t.assign(totalRays, 0.0f);
        for (std::size_t i = 0; i < subset.rays.size(); ++i) {
            answers.object[subset.index[i]] = engine.Resolve(out[i].handle);
            answers.t[subset.index[i]] = out[i].t;
        }
        return t;
    }

    // ---- Printing -------------------------------------------------------------------------------

    std::string Fixed(double v, int digits) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*f", digits, v);
        return buf;
    }
    std::string Thousands(std::size_t n) {
        const std::string digits = std::to_string(n);
        std::string s;
        for (std::size_t i = 0; i < digits.size(); ++i) {
            if (i && (digits.size() - i) % 3 == 0) {
                s.push_back(',');
            }
            s.push_back(digits[i]);
        }
        return s;
    }
    std::string NsCell(const Timing& t, std::size_t allRays) {
        if (!t.run) {
            return "n/a";
        }
        std::string s = Fixed(t.nsPerRay, t.nsPerRay < 100 ? 1 : 0);
        if (t.rays != allRays) {
            s += " (" + Thousands(t.rays) + (t.cut ? " rays, cut" : " rays") + ")";
        }
        return s;
    }
    std::string Ratio(const Timing& ours, const Timing& other) {
        if (!ours.run || !other.run || !(ours.nsPerRay > 0)) {
            return "n/a";
        }
        const double r = other.nsPerRay / ours.nsPerRay;
        return Fixed(r, r < 0.1 ? 4 : 2) + "x";
    }

    // The 1-minute load average: other work on the machine skews every figure.
    std::string LoadAverage() {
        std::ifstream f("/proc/loadavg");
        std::string one;
        f >> one;
        return one.empty() ? "unknown" : one;
    }

    std::string CpuName() {
        std::ifstream f("/proc/cpuinfo");
        for (std::string line; std::getline(f, line);) {
            if (line.rfind("model name", 0) == 0) {
                const auto p = line.find(':');
                return p == std::string::npos ? line : line.substr(p + 2);
            }
        }
        return "unknown CPU";
    }

    constexpr int PairCount = 12;

    struct SizeResult {
        std::size_t n = 0;
        EngineRun runs[EngineCount];
        Agreement agree[PairCount][2];  // pairs below, by ray set
        std::size_t insideRays[2] = {0, 0};
        std::vector<char> inside[2];  // per ray: its origin is inside an object
        std::size_t rayCount[2] = {0, 0};
    };
    const char* const pairNames[PairCount] = {"ours vs exhaustive loop", "ours vs Bullet", "ours vs Embree triangles",
                                              "Bullet vs Embree triangles", "batch 1 thread vs ours", "batch 2 threads vs ours",
                                              "ours vs Embree user, medium", "ours vs Embree user, high",
                                              "ours vs Embree user, medium, 8-ray packets", "ours vs Embree user, high, 8-ray packets",
                                              "ours vs Embree user, medium, 16-ray packets", "ours vs Embree user, high, 16-ray packets"};
    const EngineId pairs[PairCount][2] = {{Ours, Exhaustive}, {Ours, Bullet}, {Ours, Embree},
                                          {Bullet, Embree}, {Batch1, Ours}, {Batch2, Ours},
                                          {Ours, UserMedium}, {Ours, UserHigh}, {Ours, UserMedium8},
                                          {Ours, UserHigh8}, {Ours, UserMedium16}, {Ours, UserHigh16}};
    // Pairs that must agree exactly: same object and bit-equal distance on every ray.
    bool MustBeIdentical(int p) { return p == 0 || p >= 4; }

    void PrintSize(const SizeResult& r) {
        const std::size_t spheres = (r.n + 2) / 3, aabbs = (r.n + 1) / 3, obbs = r.n / 3;
        std::printf("\n### %s objects (%s spheres, %s AABBs, %s OBBs)\n\n", Thousands(r.n).c_str(),
                    Thousands(spheres).c_str(), Thousands(aabbs).c_str(), Thousands(obbs).c_str());
        std::printf("| engine | build ms | index B/object | total B/object | incoherent ns/ray | coherent ns/ray |\n");
        std::printf("|---|--:|--:|--:|--:|--:|\n");
        for (int e = 0; e < EngineCount; ++e) {
            const EngineRun& run = r.runs[e];
            const bool buildRow = e == Ours || e == Bullet || e == Embree || e == UserMedium || e == UserHigh;
            const double n = static_cast<double>(r.n);
            std::printf("| %s | %s | %s | %s | %s | %s |\n", engineNames[e],
                        buildRow && run.available ? Fixed(run.build.buildMs, 1).c_str() : "",
                        buildRow && run.available ? Fixed(static_cast<double>(run.build.accelBytes) / n, 1).c_str() : "",
                        buildRow && run.available ? Fixed(static_cast<double>(run.build.accelBytes + run.build.sceneBytes) / n, 1).c_str() : "",
                        NsCell(run.timing[0], r.rayCount[0]).c_str(), NsCell(run.timing[1], r.rayCount[1]).c_str());
        }
        const Timing* o = r.runs[Ours].timing;
        std::printf("\nThroughput, ours / other (times faster): Bullet %s incoherent, %s coherent; "
                    "Embree %s incoherent, %s coherent.\n",
                    Ratio(o[0], r.runs[Bullet].timing[0]).c_str(), Ratio(o[1], r.runs[Bullet].timing[1]).c_str(),
                    Ratio(o[0], r.runs[Embree].timing[0]).c_str(), Ratio(o[1], r.runs[Embree].timing[1]).c_str());
        std::printf("Ours / Embree user geometry (times faster): medium %s incoherent, %s camera (rtcIntersect1), %s "
                    "camera (rtcIntersect8), %s camera (rtcIntersect16); high %s incoherent, %s camera (rtcIntersect1), %s "
                    "camera (rtcIntersect8), %s camera (rtcIntersect16).\n",
                    Ratio(o[0], r.runs[UserMedium].timing[0]).c_str(), Ratio(o[1], r.runs[UserMedium].timing[1]).c_str(),
                    Ratio(o[1], r.runs[UserMedium8].timing[1]).c_str(), Ratio(o[1], r.runs[UserMedium16].timing[1]).c_str(),
                    Ratio(o[0], r.runs[UserHigh].timing[0]).c_str(), Ratio(o[1], r.runs[UserHigh].timing[1]).c_str(),
                    Ratio(o[1], r.runs[UserHigh8].timing[1]).c_str(), Ratio(o[1], r.runs[UserHigh16].timing[1]).c_str());
        const BuildStats& ob = r.runs[Ours].build;
        std::printf("Index bytes: ours %s%s; Bullet %s; Embree %s.\n", ob.accelSource.c_str(),
                    ob.reportedBytes >= 0 ? (" (the structure itself reports " +
                                             Fixed(static_cast<double>(ob.reportedBytes) / static_cast<double>(r.n), 1) +
                                             " B/object)").c_str() : "",
                    r.runs[Bullet].build.accelSource.c_str(), r.runs[Embree].build.accelSource.c_str());
        std::printf("Build peak (extra heap while building): ours %.1f B/object, Bullet %.1f, Embree %.1f; "
                    "creating the engine's objects (not in build ms): ours %.1f ms, Bullet %.1f ms, Embree %.1f ms.\n",
                    static_cast<double>(r.runs[Ours].build.buildPeakBytes) / static_cast<double>(r.n),
                    static_cast<double>(r.runs[Bullet].build.buildPeakBytes) / static_cast<double>(r.n),
                    static_cast<double>(r.runs[Embree].build.buildPeakBytes) / static_cast<double>(r.n),
                    r.runs[Ours].build.sceneMs, r.runs[Bullet].build.sceneMs, r.runs[Embree].build.sceneMs);
        if (r.runs[UserMedium].available) {
            std::printf("Embree user geometry: build peak %.1f B/object (medium), %.1f (high); creating its objects %.1f ms, %.1f ms; "
                        "index bytes by the memory monitor + counted heap across rtcCommitScene (Bounds is called inside it).\n",
                        static_cast<double>(r.runs[UserMedium].build.buildPeakBytes) / static_cast<double>(r.n),
                        static_cast<double>(r.runs[UserHigh].build.buildPeakBytes) / static_cast<double>(r.n),
                        r.runs[UserMedium].build.sceneMs, r.runs[UserHigh].build.sceneMs);
        }

        std::printf("\nAgreement on the closest object (rays starting inside an object left out: %s of %s "
                    "incoherent, %s of %s coherent):\n\n",
                    Thousands(r.insideRays[0]).c_str(), Thousands(r.rayCount[0]).c_str(),
                    Thousands(r.insideRays[1]).c_str(), Thousands(r.rayCount[1]).c_str());
        std::printf("| pair | incoherent | coherent |\n|---|--:|--:|\n");
        for (int p = 0; p < PairCount; ++p) {
            if (!r.runs[pairs[p][0]].timing[0].run || !r.runs[pairs[p][1]].timing[0].run) {
                continue;
            }
            std::string cells[2];
            for (int s = 0; s < 2; ++s) {
                const Agreement& g = r.agree[p][s];
                cells[s] = Fixed(g.Percent(), 3) + "% of " + Thousands(g.compared);
                if (g.Differ()) {
                    cells[s] += " (" + Thousands(g.Differ()) + " differ: " + Thousands(g.nearTies) + " near ties, " +
                                Thousands(g.grazing) + " grazing, " + Thousands(g.edges) + " edge, " +
                                Thousands(g.nearOrigin) + " near origin, " +
                                Thousands(g.Unexplained()) + " unexplained)";
                }
                if (MustBeIdentical(p)) {
                    cells[s] += "; identical distance " + Fixed(g.compared ? 100.0 * static_cast<double>(g.identical) / static_cast<double>(g.compared) : 0.0, 3) + "%";
                }
            }
            std::printf("| %s | %s | %s |\n", pairNames[p], cells[0].c_str(), cells[1].c_str());
        }
        for (int s = 0; s < 2; ++s) {
            const Answers& ao = r.runs[Ours].answers[s];
            const Answers& ab = r.runs[Bullet].answers[s];
            const Answers& ae = r.runs[Embree].answers[s];
            if (ao.object.empty() || ab.object.empty() || ae.object.empty()) {
                continue;
            }
            std::size_t bulletOdd = 0, embreeOdd = 0, oursOdd = 0, allDiffer = 0;
            for (std::size_t i = 0; i < ao.object.size(); ++i) {
                if (ao.object[i] == -2 || ab.object[i] == -2 || ae.object[i] == -2 || r.inside[s][i]) {
                    continue;
                }
                const int o = ao.object[i], b = ab.object[i], e = ae.object[i];
                bulletOdd += (o == e && b != o) ? 1 : 0;
                embreeOdd += (o == b && e != o) ? 1 : 0;
                oursOdd += (b == e && o != b) ? 1 : 0;
                allDiffer += (o != b && o != e && b != e) ? 1 : 0;
            }
            std::printf("%s%s rays, two against one: Bullet alone %s, Embree alone %s, ours alone %s, all three differ %s.\n",
                        s == 0 ? "\n" : "", s == 0 ? "Incoherent" : "Coherent", Thousands(bulletOdd).c_str(),
                        Thousands(embreeOdd).c_str(), Thousands(oursOdd).c_str(), Thousands(allDiffer).c_str());
        }
        std::printf("\nNear tie: both hit, distances within 1e-3 + 1e-4 t. Grazing: the nearer answer is an object the "
                    "ray passes within 0.05 + 5e-4 t of (closest approach, by golden-section search on the exact "
                    "signed distance). Edge: the nearer answer is a box entered within 1e-3 + 1e-4 t of one of its edges, where "
                    "triangle tests that are not watertight can slip through. Near origin: the nearer answer is hit within 0.05 "
                    "of the origin (inside Bullet's 0.04 collision margin). Unexplained: none of these. Identical "
                    "distance: same object and bit-equal distance.\n");
    }

    void PrintSummary(const std::vector<SizeResult>& results) {
        std::printf("\n## Summary (one thread; ns per ray; ratio = how many times ours' throughput)\n\n");
        std::printf("| objects | ours incoh. | Bullet incoh. | Embree incoh. | ours/Bullet | ours/Embree "
                    "| ours coh. | Bullet coh. | Embree coh. | ours/Bullet | ours/Embree | build ms ours / Bullet / Embree "
                    "| index B/object ours / Bullet / Embree | batch incoh. 1 / 2 threads "
                    "| Embree user incoh. medium / high | ours/Embree user incoh. medium / high "
                    "| Embree user coh. rtcIntersect1 medium / high | Embree user coh. rtcIntersect8 medium / high "
                    "| Embree user coh. rtcIntersect16 medium / high | ours/Embree user coh., fastest Embree user row "
                    "| build ms Embree user medium / high |\n");
        std::printf("|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
        for (const SizeResult& r : results) {
            const auto& ru = r.runs;
            auto ns = [](const Timing& t) { return t.run ? Fixed(t.nsPerRay, t.nsPerRay < 100 ? 1 : 0) : std::string("n/a"); };
            auto bpo = [&](int e) {
                return ru[e].available ? Fixed(static_cast<double>(ru[e].build.accelBytes) / static_cast<double>(r.n), 0) : "n/a";
            };
            auto ms = [&](int e) { return ru[e].available ? Fixed(ru[e].build.buildMs, 1) : "n/a"; };
            const std::string batch = ru[Batch1].timing[0].run && ru[Batch2].timing[0].run
                ? ns(ru[Batch1].timing[0]) + " / " + ns(ru[Batch2].timing[0]) + " (" +
                      Fixed(ru[Batch1].timing[0].nsPerRay / ru[Batch2].timing[0].nsPerRay, 2) + "x)"
                : std::string("n/a");
            std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s / %s / %s | %s / %s / %s | %s ",
                        CountName(r.n).c_str(), ns(ru[Ours].timing[0]).c_str(), ns(ru[Bullet].timing[0]).c_str(),
                        ns(ru[Embree].timing[0]).c_str(), Ratio(ru[Ours].timing[0], ru[Bullet].timing[0]).c_str(),
                        Ratio(ru[Ours].timing[0], ru[Embree].timing[0]).c_str(), ns(ru[Ours].timing[1]).c_str(),
                        ns(ru[Bullet].timing[1]).c_str(), ns(ru[Embree].timing[1]).c_str(),
                        Ratio(ru[Ours].timing[1], ru[Bullet].timing[1]).c_str(),
                        Ratio(ru[Ours].timing[1], ru[Embree].timing[1]).c_str(), ms(Ours).c_str(), ms(Bullet).c_str(),
                        ms(Embree).c_str(),
                        bpo(Ours).c_str(), bpo(Bullet).c_str(), bpo(Embree).c_str(), batch.c_str());
            // The Embree user-geometry columns, on the same line (the README's table row).
            auto pair = [&](int a, int b) { return ns(ru[a].timing[0]) + " / " + ns(ru[b].timing[0]); };
            auto pairCoh = [&](int a, int b) { return ns(ru[a].timing[1]) + " / " + ns(ru[b].timing[1]); };
            int fastest = -1;
            for (int e = UserMedium; e < EngineCount; ++e) {
                if (ru[e].timing[1].run && (fastest < 0 || ru[e].timing[1].nsPerRay < ru[fastest].timing[1].nsPerRay)) {
                    fastest = e;
                }
            }
            const std::string best = fastest < 0 ? std::string("n/a")
                : Ratio(ru[Ours].timing[1], ru[fastest].timing[1]) + " (" + std::string(engineNames[fastest]).substr(22) + ")";
            std::printf("| %s | %s | %s | %s | %s | %s | %s / %s |\n", pair(UserMedium, UserHigh).c_str(),
                        (Ratio(ru[Ours].timing[0], ru[UserMedium].timing[0]) + " / " + Ratio(ru[Ours].timing[0], ru[UserHigh].timing[0])).c_str(),
                        pairCoh(UserMedium, UserHigh).c_str(), pairCoh(UserMedium8, UserHigh8).c_str(),
                        pairCoh(UserMedium16, UserHigh16).c_str(), best.c_str(), ms(UserMedium).c_str(), ms(UserHigh).c_str());
        }

        const SizeResult* at100k = nullptr;
        for (const SizeResult& r : results) {
            at100k = r.n == 100000 ? &r : at100k;
        }
        std::printf("\n## Targets (issue 5, at 100k objects, one thread, incoherent rays)\n\n");
        if (!at100k) {
            std::printf("100k objects were not run (add 100k to --sizes).\n");
            return;
        }
        const auto& ru = at100k->runs;
        const Timing& ours = ru[Ours].timing[0];
        auto row = [](const char* what, const char* goal, const std::string& measured, std::optional<bool> pass) {
            std::printf("| %s | %s | %s | %s |\n", what, goal, measured.c_str(), !pass ? "n/a" : (*pass ? "PASS" : "MISS"));
        };
        auto ratio = [&](const Timing& other) -> std::optional<double> {
            return ours.run && other.run ? std::optional<double>(other.nsPerRay / ours.nsPerRay) : std::nullopt;
        };
        std::printf("| target | goal | measured | result |\n|---|---|--:|---|\n");
        const auto rb = ratio(ru[Bullet].timing[0]);
        row("throughput vs Bullet", ">= 30x", rb ? Fixed(*rb, 2) + "x" : "n/a", rb ? std::optional<bool>(*rb >= 30.0) : std::nullopt);
        const auto re = ratio(ru[Embree].timing[0]);
        row("throughput vs Embree triangles", ">= 2x", re ? Fixed(*re, 2) + "x" : "n/a", re ? std::optional<bool>(*re >= 2.0) : std::nullopt);
        // Issue 12: Embree at its best is the baseline, its faster user-geometry build quality.
        std::optional<double> ru12;
        for (int e : {UserMedium, UserHigh}) {
            const auto q = ratio(ru[e].timing[0]);
            ru12 = q && (!ru12 || *q < *ru12) ? q : ru12;
        }
        row("throughput vs Embree user geometry (faster of medium/high)", ">= 2x", ru12 ? Fixed(*ru12, 2) + "x" : "n/a",
            ru12 ? std::optional<bool>(*ru12 >= 2.0) : std::nullopt);
        row("incoherent ray", "< 0.5 us", Fixed(ours.nsPerRay / 1000.0, 3) + " us", ours.nsPerRay < 500.0);
        row("build, 100k objects", "< 50 ms", Fixed(ru[Ours].build.buildMs, 1) + " ms", ru[Ours].build.buildMs < 50.0);
        // The target is the tree's memory: the structure's own count where it gives one, with the
        // heap counted across the build (which also holds retained build scratch) beside it.
        const double counted = static_cast<double>(ru[Ours].build.accelBytes) / 100000.0;
        const double reported = static_cast<double>(ru[Ours].build.reportedBytes) / 100000.0;
        if (ru[Ours].build.reportedBytes >= 0) {
            row("tree memory", "< 64 B/object", Fixed(reported, 1) + " B (counted heap " + Fixed(counted, 1) + " B)",
                reported < 64.0);
        } else {
            row("tree memory", "< 64 B/object", Fixed(counted, 1) + " B (counted heap)", counted < 64.0);
        }
        const Timing& b1 = ru[Batch1].timing[0];
        const Timing& b2 = ru[Batch2].timing[0];
        if (b1.run && b2.run) {
            const double s = b1.nsPerRay / b2.nsPerRay;
            row("batch, 2 threads vs 1", ">= 1.8x", Fixed(s, 2) + "x", s >= 1.8);
        } else {
            row("batch, 2 threads vs 1", ">= 1.8x", OursEngine::HasBatch() ? "n/a (skipped)" : "n/a (no batch call)", std::nullopt);
        }
    }
}

int main(int argc, char** argv) {
    InstallBulletAllocator();  // before Bullet allocates anything
    const std::optional<Options> parsed = ParseOptions(argc, argv);
    if (!parsed) {
        return argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) ? 0 : 2;
    }
    const Options& o = *parsed;

    std::printf("# raycast-bench\n\n");
    std::printf("Command: `%s`\n", o.commandLine.c_str());
    std::printf("Reproduce: `cmake --preset release && cmake --build --preset release --target raycast-bench && "
                "build/release/tests/bench/raycast-bench`\n");
    std::printf("Machine: %s, %u hardware threads. Bullet %s (btCollisionWorld, btDbvtBroadphase with deferred pairs%s, rayTest with "
                "ClosestRayResultCallback, %s ray/convex test), Embree %s (threads=1 device, RTC_BUILD_QUALITY_%s, point spheres + 12 "
                "triangles per box, rtcIntersect1; and one RTC_GEOMETRY_TYPE_USER geometry, one primitive per object, "
                "whose intersect callback calls our RayPrimitives.h tests with our tie rule, RTC_BUILD_QUALITY_MEDIUM and "
                "_HIGH, per ray through rtcIntersect1 and in packets of 8 (and 16) rays through rtcIntersect8 (16), coherent "
                "context flag: incoherent rays 8 (16) consecutive ones, camera rays %s).\n",
                CpuName().c_str(), std::thread::hardware_concurrency(), BulletVersion().c_str(),
                o.bulletOptimise ? " + optimize()" : "", o.bulletGjk ? "GJK" : "sub-simplex", EmbreeVersion().c_str(),
                o.embreeQuality == EmbreeQuality::High ? "HIGH" : "MEDIUM",
                o.embreeTiles ? "4x2 (4x4) pixel tiles" : "8 (16) neighbouring pixels of one row");
    const bool avx512 = CpuHasAvx512();
    std::printf("AVX-512F on this CPU (__builtin_cpu_supports): %s%s.\n", avx512 ? "yes" : "no",
                avx512 ? "" : "; the rtcIntersect16 rows are skipped");
    std::printf("Load average (1 min) at start: %s.\n", LoadAverage().c_str());
#ifndef NDEBUG
    std::printf("WARNING: assertions are on; figures are only meaningful from the release preset.\n");
#endif
    std::printf("Rays: %s incoherent (origins uniform in the 1000 x 100 x 1000 volume, directions uniform, "
                "length %.0f) and %dx%d coherent camera rays (BuildRayFromMouse per pixel). Median of %d timed "
                "passes after a warm-up pass, one thread except the batch rows. Batch: %s.\n",
                Thousands(o.incoherentRays).c_str(), static_cast<double>(RayLength), o.width, o.height, o.repeats,
                OursEngine::BatchDescription());
    std::fflush(stdout);

    const std::vector<Ray> incoherent = MakeIncoherentRays(o.incoherentRays, o.seed ^ 0xA5A5A5A5ull);
    const CameraRays camera = MakeCameraRays(o.width, o.height);

    std::vector<SizeResult> results;
    bool agreementOk = true;
    for (const std::size_t n : o.sizes) {
        SizeResult r;
        r.n = n;
        r.rayCount[0] = incoherent.size();
        r.rayCount[1] = camera.rays.size();
        const std::vector<SceneObject> objects = MakeScene(n, o.seed + n);

        std::vector<char>* inside = r.inside;
        {
            const InsideOracle oracle(objects);
            for (int s = 0; s < 2; ++s) {
                const std::vector<Ray>& rays = s == 0 ? incoherent : camera.rays;
                inside[s].resize(rays.size());
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    inside[s][i] = oracle.Inside(rays[i].GetPosition()) ? 1 : 0;
                    r.insideRays[s] += static_cast<std::size_t>(inside[s][i]);
                }
            }
        }

        OursEngine ours;
        std::unique_ptr<Engine> bullet, embree;
        std::unique_ptr<EmbreeUserEngine> user[2];  // medium, high
        r.runs[Ours].build = ours.Build(objects);
        if (!o.skipBullet) {
            bullet = MakeBulletEngine(o.bulletOptimise, o.bulletGjk);
            r.runs[Bullet].build = bullet->Build(objects);
        }
        if (!o.skipEmbree) {
            embree = MakeEmbreeEngine(o.embreeQuality);
            r.runs[Embree].build = embree->Build(objects);
        }
        r.runs[Exhaustive].available = !o.skipExhaustive;
        r.runs[Ours].available = true;
        r.runs[Batch1].available = r.runs[Batch2].available = OursEngine::HasBatch() && !o.skipBatch;
        r.runs[Bullet].available = bullet != nullptr;
        r.runs[Embree].available = embree != nullptr;
        if (!o.skipEmbreeUser) {
            for (int q = 0; q < 2; ++q) {
                user[q] = MakeEmbreeUserEngine(q == 0 ? EmbreeQuality::Medium : EmbreeQuality::High);
                r.runs[UserMedium + q].build = user[q]->Build(objects);
                r.runs[UserMedium + q].available = r.runs[UserMedium8 + q].available = true;
                r.runs[UserMedium16 + q].available = avx512;
            }
            std::printf("\nEmbree's native packet kernels here: 8-wide %s, 16-wide %s.\n", user[0]->NativePackets(8) ? "yes" : "no",
                        user[0]->NativePackets(16) ? "yes" : "no");
            if (!avx512) {
                std::printf("rtcIntersect16 rows skipped: this CPU has no AVX-512F.\n");
            }
        }

        for (int e = 0; e < EngineCount; ++e) {
            EngineRun& run = r.runs[e];
            const RayPlan plan = PlanFor(static_cast<EngineId>(e), n, o);
            if (!run.available || !plan.run) {
                continue;
            }
            Engine* engine = e == Bullet ? bullet.get() : e == Embree ? embree.get()
                           : IsUser(e) ? static_cast<Engine*>(user[BuildOf(e) - UserMedium].get()) : &ours;
            if (IsUser(e)) {
                user[BuildOf(e) - UserMedium]->SetCast(CastOf(e));
                user[BuildOf(e) - UserMedium]->SetImage(0, false);
            }
            ours.SetMode(e == Exhaustive ? OursMode::Exhaustive : e == Batch1 ? OursMode::Batch1
                         : e == Batch2 ? OursMode::Batch2 : OursMode::Closest);
            std::fprintf(stderr, "[%s] %s ...\n", CountName(n).c_str(), engineNames[e]);
            run.timing[0] = TimeEngine(*engine, Prefix(incoherent, plan.incoherent ? plan.incoherent : incoherent.size()),
                                       true, camera, 1, o, run.answers[0], incoherent.size());
            if (IsUser(e)) {
                user[BuildOf(e) - UserMedium]->SetImage(camera.width, o.embreeTiles);
            }
            run.timing[1] = TimeEngine(*engine, EveryNthRow(camera, plan.rowStride), false, camera, plan.rowStride, o,
                                       run.answers[1], camera.rays.size());
        }
        for (int p = 0; p < PairCount; ++p) {
            for (int s = 0; s < 2; ++s) {
                if (r.runs[pairs[p][0]].timing[s].run && r.runs[pairs[p][1]].timing[s].run) {
                    const std::string what = CountName(n) + " " + pairNames[p] + (s == 0 ? ", incoherent" : ", coherent");
                    r.agree[p][s] = Compare(r.runs[pairs[p][0]].answers[s], r.runs[pairs[p][1]].answers[s], inside[s],
                                            s == 0 ? std::span<const Ray>(incoherent) : std::span<const Ray>(camera.rays),
                                            objects, o.showMismatches, what.c_str());
                    // Ours must match the exhaustive loop, and the batch call and Embree's user geometry
                    // (our shape tests and tie rule behind Embree's BVH) must match ours exactly;
                    // every difference from Embree must be explained (near tie, grazing, edge), and
                    // all but 0.5% of those from Bullet (its sub-simplex cast is approximate).
                    const Agreement& g = r.agree[p][s];
                    if (MustBeIdentical(p)) {
                        agreementOk = agreementOk && g.same == g.compared && g.identical == g.compared;
                    } else if (p == 2) {
                        agreementOk = agreementOk && g.Unexplained() == 0;
                    } else if (p == 1) {
                        agreementOk = agreementOk && static_cast<double>(g.Unexplained()) <= 0.005 * static_cast<double>(g.compared);
                    }
                }
            }
        }
        PrintSize(r);
        std::fflush(stdout);
        for (auto& run : r.runs) {
            for (auto& a : run.answers) {
                a = {};
            }
        }
        results.push_back(std::move(r));
    }
    PrintSummary(results);
    std::printf("\nLoad average (1 min) at the end: %s.\n", LoadAverage().c_str());
    if (o.quick) {
        std::printf("\nquick agreement check: %s\n", agreementOk ? "ok" : "FAILED");
        return agreementOk ? 0 : 1;
    }
    return 0;
}
