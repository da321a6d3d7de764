// raycast-bench: GameWorld's closest-hit query against the tutorial's exhaustive loop, Bullet 3 and
// Embree 3, on the same deterministic scenes and the same rays, in one process.
// `raycast-bench --help` lists the options; the README gives the command and the table.
#include "Agreement.h"
#include "AllocationCounter.h"
#include "BenchMachine.h"
#include "BenchOptions.h"
#include "BenchReport.h"
#include "BenchScene.h"
#include "BenchTiming.h"
#include "Engines.h"
#include "MeshBench.h"
#include "RayQueryPath.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using NCL::CSC8503::ActiveRayQueryPath;
using NCL::CSC8503::RayQueryPath;
using NCL::CSC8503::RayQueryPathAvailable;
using NCL::CSC8503::RayQueryPathName;
using NCL::CSC8503::SetRayQueryPath;

namespace RaycastBench {
namespace {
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

    // The rays of one ray set an engine is timed on: a prefix of the incoherent rays (set 0) or
    // every k-th camera row (set 1), split into rays whose origin is outside every object (`rest`)
    // and rays whose origin is inside one, which are timed apart.
    struct RaySets {
        RaySubset rest, inside;
    };
    struct SetKey {
        int set = 0;
        std::size_t count = 0;  // set 0: prefix length; set 1: row stride
        auto operator<=>(const SetKey&) const = default;
    };

    class RayLibrary {
    public:
        RayLibrary(const std::vector<Ray>& incoherent, const CameraRays& camera, const std::vector<char>* inside)
            : incoherent(incoherent), camera(camera), inside(inside) {}
        const RaySets& Get(SetKey key) {
            auto it = cache.find(key);
            if (it == cache.end()) {
                const RaySubset all = key.set == 0 ? Prefix(incoherent, key.count)
                                                   : EveryNthRow(camera, static_cast<int>(key.count));
                RaySets s;
                for (std::size_t i = 0; i < all.rays.size(); ++i) {
                    RaySubset& to = inside[key.set][all.index[i]] ? s.inside : s.rest;
                    to.rays.push_back(all.rays[i]);
                    to.index.push_back(all.index[i]);
                }
                it = cache.emplace(key, std::move(s)).first;
            }
            return it->second;
        }

    private:
        const std::vector<Ray>& incoherent;
        const CameraRays& camera;
        const std::vector<char>* inside;
        std::map<SetKey, RaySets> cache;
    };

    void Record(Answers& answers, const Engine& engine, const RaySubset& s, const std::vector<RawHit>& out) {
        for (std::size_t i = 0; i < s.rays.size(); ++i) {
            answers.object[s.index[i]] = engine.Resolve(out[i].handle);
            answers.t[s.index[i]] = out[i].t;
        }
    }

    // Every engine of one scene size, interleaved: after a warm-up pass of each (which also sets
    // its ray counts within --budget), repeat r times every engine once before repeat r + 1, so
    // that drift in the machine's load falls on every engine alike.
    struct Schedule {
        struct Slot {
            Engine* engine = nullptr;
            SetKey key[2];
            bool cut[2] = {false, false};
            Passes rest[2], inside[2];
        };
        Slot slots[EngineCount];
    };
}
}  // namespace RaycastBench

int main(int argc, char** argv) {
    using namespace RaycastBench;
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
    std::printf("Built with: %s.\n", CompileFlags().c_str());
    std::printf("CPU: %s; %s (__builtin_cpu_supports); %u hardware threads.\n", CpuName().c_str(), CpuIsa().c_str(),
                std::thread::hardware_concurrency());
    std::printf("Engines: Bullet %s (btCollisionWorld, btDbvtBroadphase with deferred pairs%s, rayTest with "
                "ClosestRayResultCallback, %s ray/convex test), Embree %s (threads=1 device, RTC_BUILD_QUALITY_%s, point spheres + 12 "
                "triangles per box, rtcIntersect1; and one RTC_GEOMETRY_TYPE_USER geometry, one primitive per object, "
                "whose intersect callback calls our RayPrimitives.h tests with our tie rule, RTC_BUILD_QUALITY_MEDIUM and "
                "_HIGH, per ray through rtcIntersect1 and in packets of 8 (and 16) rays through rtcIntersect8 (16), coherent "
                "context flag: incoherent rays 8 (16) consecutive ones, camera rays %s).\n",
                BulletVersion().c_str(), o.bulletOptimise ? " + optimize()" : "", o.bulletGjk ? "GJK" : "sub-simplex",
                EmbreeVersion().c_str(), o.embreeQuality == EmbreeQuality::High ? "HIGH" : "MEDIUM",
                o.embreeTiles ? "4x2 (4x4) pixel tiles" : "8 (16) neighbouring pixels of one row");
    std::printf("CPU time: one clock read costs %.0f ns of it here, taken off each pass.\n",
                CpuClockOverheadSeconds() * 1e9);
    // The path the world query chose at start (RayQueryPath.h; NCL_RAY_QUERY_PATH can force one).
    const RayQueryPath bestPath = ActiveRayQueryPath();
    NCL::CSC8503::SetBatchInterleave(o.batchInterleave == "always"  ? NCL::CSC8503::BatchInterleave::Always
                                     : o.batchInterleave == "never" ? NCL::CSC8503::BatchInterleave::Never
                                                                    : NCL::CSC8503::BatchInterleave::Auto);
    std::printf("World query path: %s (the forced-path rows run the others on the same world). Batch rows: "
                "camera rays in RaycastPixels' order (8x8 tiles of 4x4 quads, 64-ray packets); incoherent runs of 16 walked %s.\n",
                RayQueryPathName(bestPath),
                o.batchInterleave == "always"  ? "interleaved (--batch-interleave always)"
                : o.batchInterleave == "never" ? "one ray at a time (--batch-interleave never)"
                                               : "interleaved when the structure passes 32 MiB, else one at a time");
    const bool avx512 = CpuHasAvx512();
    if (!avx512) {
        std::printf("No AVX-512F on this CPU: the rtcIntersect16 rows are skipped.\n");
    }
    {
        const char* buildThreads = std::getenv("NCL_BVH_BUILD_THREADS");
        std::printf("Ours builds on %s.\n", buildThreads && *buildThreads
                                                ? (std::string("NCL_BVH_BUILD_THREADS=") + buildThreads + " thread(s)").c_str()
                                                : "the machine's threads past 8192 objects (NCL_BVH_BUILD_THREADS unset)");
    }
    std::printf("Load average (1 min) at start: %s.\n", LoadAverage().c_str());
#ifndef NDEBUG
    std::printf("WARNING: assertions are on; figures are only meaningful from the release preset.\n");
#endif
    std::printf("Rays: %s incoherent (origins uniform in the 1000 x 100 x 1000 volume, directions uniform, "
                "length %.0f) and %dx%d coherent camera rays (BuildRayFromMouse per pixel). Each engine has one warm-up "
                "pass, then %d timed pass(es) interleaved: pass r of every engine runs before pass r + 1 of any. "
                "Reported: the median pass (wall clock), the fastest pass and the median process CPU time "
                "(CLOCK_PROCESS_CPUTIME_ID, every thread, so up to twice the wall time on the 2-thread batch row). One thread "
                "except the batch rows. Batch: %s.\n",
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
        // A forced-path row is worth a row only when it is not the path the Ours row takes.
        auto forcedAvailable = [&](RayQueryPath p) { return p != bestPath && RayQueryPathAvailable(p); };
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
        r.runs[OursAVX2].available = !o.skipPaths && forcedAvailable(RayQueryPath::AVX2);
        r.runs[OursBaseline].available = !o.skipPaths && forcedAvailable(RayQueryPath::Baseline);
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

        // Sets an engine up for one set of rays (0 incoherent, 1 camera) and returns it; a camera
        // subset of whole rows lets the user-geometry packet rows cast screen tiles.
        auto configure = [&](int e, int set, bool wholeRows) -> Engine* {
            ours.SetMode(e == Exhaustive ? OursMode::Exhaustive : e == Batch1 ? OursMode::Batch1
                         : e == Batch2 ? OursMode::Batch2 : OursMode::Closest);
            SetRayQueryPath(e == OursAVX2 ? RayQueryPath::AVX2 : e == OursBaseline ? RayQueryPath::Baseline : bestPath);
            ours.SetImage(set == 1 && wholeRows && o.embreeTiles && (e == Batch1 || e == Batch2) ? camera.width : 0);
            if (IsUser(e)) {
                EmbreeUserEngine& u = *user[BuildOf(e) - UserMedium];
                u.SetCast(CastOf(e));
                u.SetImage(set == 1 && wholeRows ? camera.width : 0, o.embreeTiles);
                return &u;
            }
            return e == Bullet ? bullet.get() : e == Embree ? embree.get() : &ours;
        };
        RayLibrary library(incoherent, camera, inside);
        Schedule schedule;
        std::vector<RawHit> out;
        // Warm-up: up to 20k rays of each set, and a probe of the pass time against --budget.
        for (int e = 0; e < EngineCount; ++e) {
            const RayPlan plan = PlanFor(static_cast<EngineId>(e), n, o);
            if (!r.runs[e].available || !plan.run) {
                continue;
            }
            Schedule::Slot& slot = schedule.slots[e];
            slot.key[0] = {0, plan.incoherent ? plan.incoherent : incoherent.size()};
            slot.key[1] = {1, static_cast<std::size_t>(plan.rowStride)};
            std::fprintf(stderr, "[%s] warm-up: %s ...\n", CountName(n).c_str(), engineNames[e]);
            for (int s = 0; s < 2; ++s) {
                const RaySubset& rays = library.Get(slot.key[s]).rest;
                const std::size_t warm = std::min<std::size_t>(rays.rays.size(), 20000);
                Engine* engine = configure(e, s, false);
                out.resize(warm);
                const double w0 = WallSeconds();
                engine->Cast(std::span<const Ray>(rays.rays.data(), warm), std::span<RawHit>(out.data(), warm));
                const double estimate = (WallSeconds() - w0) / static_cast<double>(std::max<std::size_t>(warm, 1)) *
                                        static_cast<double>(rays.rays.size());
                if (estimate > o.budgetSeconds) {
                    const double keep = o.budgetSeconds / estimate;
                    const std::size_t total = rays.rays.size() + library.Get(slot.key[s]).inside.rays.size();
                    slot.key[s].count = s == 0
                        ? std::max<std::size_t>(1000, static_cast<std::size_t>(keep * static_cast<double>(total)))
                        : static_cast<std::size_t>(std::ceil(static_cast<double>(slot.key[s].count) / keep));
                    slot.cut[s] = true;
                }
            }
            slot.engine = configure(e, 0, false);
        }
        for (int rep = 0; rep < o.repeats; ++rep) {
            const bool last = rep + 1 == o.repeats;
            std::fprintf(stderr, "[%s] pass %d of %d, every engine ...\n", CountName(n).c_str(), rep + 1, o.repeats);
            for (int e = 0; e < EngineCount; ++e) {
                Schedule::Slot& slot = schedule.slots[e];
                if (!slot.engine) {
                    continue;
                }
                for (int s = 0; s < 2; ++s) {
                    const RaySets& sets = library.Get(slot.key[s]);
                    Engine* engine = configure(e, s, sets.inside.rays.empty());
                    Answers& answers = r.runs[e].answers[s];
                    if (last) {
                        answers.object.assign(r.rayCount[s], -2);
                        answers.t.assign(r.rayCount[s], 0.0f);
                    }
                    slot.rest[s].Time(*engine, sets.rest, out);
                    if (last) {
                        Record(answers, *engine, sets.rest, out);
                    }
                    engine = configure(e, s, false);
                    slot.inside[s].Time(*engine, sets.inside, out);
                    if (last) {
                        Record(answers, *engine, sets.inside, out);
                    }
                }
            }
        }
        for (int e = 0; e < EngineCount; ++e) {
            const Schedule::Slot& slot = schedule.slots[e];
            if (!slot.engine) {
                continue;
            }
            for (int s = 0; s < 2; ++s) {
                const RaySets& sets = library.Get(slot.key[s]);
                r.runs[e].timing[s] = slot.rest[s].Result(sets.rest.rays.size(), slot.cut[s]);
                r.runs[e].inside[s] = slot.inside[s].Result(sets.inside.rays.size(), slot.cut[s]);
            }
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
        if (o.counts) {
            // Outside the timed passes: the same rays each engine was timed on (origin outside).
            std::fprintf(stderr, "[%s] counting the work per ray ...\n", CountName(n).c_str());
            for (const int e : {static_cast<int>(Ours), static_cast<int>(Batch1), static_cast<int>(UserMedium), static_cast<int>(UserHigh),
                                static_cast<int>(UserMedium8), static_cast<int>(UserHigh8),
                                static_cast<int>(UserMedium16), static_cast<int>(UserHigh16)}) {
                const Schedule::Slot& slot = schedule.slots[e];
                if (!slot.engine) {
                    continue;
                }
                for (int s = 0; s < 2; ++s) {
                    const RaySets& sets = library.Get(slot.key[s]);
                    const std::span<const Ray> rays(sets.rest.rays);
                    configure(e, s, sets.inside.rays.empty());
                    r.counts[e][s] = e == Ours     ? ours.Count(rays)
                                     : e == Batch1 ? ours.CountBatch(rays)
                                                   : user[BuildOf(e) - UserMedium]->Count(rays);
                }
            }
            r.counted = true;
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
    if (o.counts) {
        PrintCounts(results);
    }
    if (!o.skipMesh) {
        const bool meshOk = RunMeshBench(o, avx512);
        agreementOk = agreementOk && meshOk;
    }
    std::printf("\nLoad average (1 min) at the end: %s.\n", LoadAverage().c_str());
    if (o.quick) {
        std::printf("\nquick agreement check: %s\n", agreementOk ? "ok" : "FAILED");
        return agreementOk ? 0 : 1;
    }
    return 0;
}
