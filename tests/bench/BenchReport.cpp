#include "BenchReport.h"

#include <cstdio>
#include <optional>
#include <string>

namespace RaycastBench {
    const char* const engineNames[EngineCount] = {
        "exhaustive loop", "ours RaycastClosest", "ours RaycastClosest, avx2 path forced",
        "ours RaycastClosest, baseline (SSE2) path forced", "ours batch, 1 thread", "ours batch, 2 threads", "Bullet",
        "Embree triangles + point spheres, rtcIntersect1",
        "Embree user geometry, medium, rtcIntersect1", "Embree user geometry, high, rtcIntersect1",
        "Embree user geometry, medium, rtcIntersect8", "Embree user geometry, high, rtcIntersect8",
        "Embree user geometry, medium, rtcIntersect16", "Embree user geometry, high, rtcIntersect16"};
    const char* const pairNames[PairCount] = {"ours vs exhaustive loop", "ours vs Bullet", "ours vs Embree triangles",
                                              "Bullet vs Embree triangles", "batch 1 thread vs ours", "batch 2 threads vs ours",
                                              "ours vs Embree user, medium", "ours vs Embree user, high",
                                              "ours vs Embree user, medium, 8-ray packets", "ours vs Embree user, high, 8-ray packets",
                                              "ours vs Embree user, medium, 16-ray packets", "ours vs Embree user, high, 16-ray packets",
                                              "avx2 path vs ours", "baseline path vs ours"};
    const EngineId pairs[PairCount][2] = {{Ours, Exhaustive}, {Ours, Bullet}, {Ours, Embree},
                                          {Bullet, Embree}, {Batch1, Ours}, {Batch2, Ours},
                                          {Ours, UserMedium}, {Ours, UserHigh}, {Ours, UserMedium8},
                                          {Ours, UserHigh8}, {Ours, UserMedium16}, {Ours, UserHigh16},
                                          {OursAVX2, Ours}, {OursBaseline, Ours}};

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

    std::string NsCell(const Timing& t, std::size_t allRays);

    namespace {
        std::string Ns(double ns) { return Fixed(ns, ns < 100 ? 1 : 0); }
    }

    std::string NsCell(const Timing& t, std::size_t allRays) {
            if (!t.run) {
                return "n/a";
            }
            if (t.rays == 0) {
                return "no rays";
            }
            std::string s = Ns(t.nsPerRay) + " (min " + Ns(t.minNsPerRay) + ", CPU " + Ns(t.cpuNsPerRay);
            if (t.rays != allRays || t.cut) {
                s += "; " + Thousands(t.rays) + (t.cut ? " rays, cut" : " rays");
            }
            return s + ")";
        }
    namespace {
        std::string Ratio(const Timing& ours, const Timing& other) {
            if (!ours.run || !other.run || !(ours.nsPerRay > 0) || ours.rays == 0 || other.rays == 0) {
                return "n/a";
            }
            const double r = other.nsPerRay / ours.nsPerRay;
            return Fixed(r, r < 0.1 ? 4 : 2) + "x";
        }
    }

    void PrintSize(const SizeResult& r) {
        const std::size_t spheres = (r.n + 2) / 3, aabbs = (r.n + 1) / 3, obbs = r.n / 3;
        std::printf("\n### %s objects (%s spheres, %s AABBs, %s OBBs)\n\n", Thousands(r.n).c_str(),
                    Thousands(spheres).c_str(), Thousands(aabbs).c_str(), Thousands(obbs).c_str());
        std::printf("ns per ray: median of the repeats (fastest repeat, median CPU time of the process). Rays whose origin "
                    "is inside an object (%s incoherent, %s coherent) are timed apart, in their own columns, and left "
                    "out of the other columns and of every ratio.\n\n",
                    Thousands(r.insideRays[0]).c_str(), Thousands(r.insideRays[1]).c_str());
        std::printf("| engine | build ms | index B/object | total B/object | incoherent ns/ray | coherent ns/ray "
                    "| incoherent, origin inside, ns/ray | coherent, origin inside, ns/ray |\n");
        std::printf("|---|--:|--:|--:|--:|--:|--:|--:|\n");
        for (int e = 0; e < EngineCount; ++e) {
            const EngineRun& run = r.runs[e];
            const bool buildRow = e == Ours || e == Bullet || e == Embree || e == UserMedium || e == UserHigh;
            const double n = static_cast<double>(r.n);
            std::printf("| %s | %s | %s | %s | %s | %s | %s | %s |\n", engineNames[e],
                        buildRow && run.available ? Fixed(run.build.buildMs, 1).c_str() : "",
                        buildRow && run.available ? Fixed(static_cast<double>(run.build.accelBytes) / n, 1).c_str() : "",
                        buildRow && run.available ? Fixed(static_cast<double>(run.build.accelBytes + run.build.sceneBytes) / n, 1).c_str() : "",
                        NsCell(run.timing[0], r.rayCount[0] - r.insideRays[0]).c_str(),
                        NsCell(run.timing[1], r.rayCount[1] - r.insideRays[1]).c_str(),
                        NsCell(run.inside[0], r.insideRays[0]).c_str(), NsCell(run.inside[1], r.insideRays[1]).c_str());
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
        std::printf("\n## Summary (one thread; ns per ray, median wall time of the repeats, rays starting outside every "
                    "object; ratio = how many times ours' throughput)\n\n");
        std::printf("| objects | ours incoh. | Bullet incoh. | Embree incoh. | ours/Bullet | ours/Embree "
                    "| ours coh. | Bullet coh. | Embree coh. | ours/Bullet | ours/Embree | build ms ours / Bullet / Embree "
                    "| index B/object ours / Bullet / Embree | batch incoh. 1 / 2 threads "
                    "| Embree user incoh. medium / high | ours/Embree user incoh. medium / high "
                    "| Embree user coh. rtcIntersect1 medium / high | Embree user coh. rtcIntersect8 medium / high "
                    "| Embree user coh. rtcIntersect16 medium / high | ours/Embree user coh., fastest Embree user row "
                    "| build ms Embree user medium / high "
                    "| origin inside, incoh. ours / Bullet / Embree triangles / Embree user medium |\n");
        std::printf("|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
        for (const SizeResult& r : results) {
            const auto& ru = r.runs;
            auto ns = [](const Timing& t) { return t.run && t.rays ? Ns(t.nsPerRay) : std::string("n/a"); };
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
            const std::string insideRow = ns(ru[Ours].inside[0]) + " / " + ns(ru[Bullet].inside[0]) + " / " +
                                          ns(ru[Embree].inside[0]) + " / " + ns(ru[UserMedium].inside[0]);
            std::printf("| %s | %s | %s | %s | %s | %s | %s / %s | %s |\n", pair(UserMedium, UserHigh).c_str(),
                        (Ratio(ru[Ours].timing[0], ru[UserMedium].timing[0]) + " / " + Ratio(ru[Ours].timing[0], ru[UserHigh].timing[0])).c_str(),
                        pairCoh(UserMedium, UserHigh).c_str(), pairCoh(UserMedium8, UserHigh8).c_str(),
                        pairCoh(UserMedium16, UserHigh16).c_str(), best.c_str(), ms(UserMedium).c_str(), ms(UserHigh).c_str(), insideRow.c_str());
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
