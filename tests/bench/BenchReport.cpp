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
}
