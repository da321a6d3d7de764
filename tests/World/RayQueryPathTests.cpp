// Every instruction-set path of the world query (RayQueryPath.h) on the same rays: each must give
// exactly what the baseline gives (object, distance, point and normal, bit for bit, for closest,
// any and all hits) and what brute force gives, over worlds deep enough that the tree has several
// levels and a delta tree.
#include "WorldRaycastPropertySupport.h"

#include "Camera.h"
#include "CollisionDetection.h"
#include "RayQueryPath.h"

#include <gtest/gtest.h>

#include <algorithm>


namespace RayQueryPathTests {
    using namespace WorldRaycastPropertySupport;
    using NCL::CSC8503::ActiveRayQueryPath;
    using NCL::CSC8503::RayQueryPath;
    using NCL::CSC8503::RayQueryPathAvailable;
    using NCL::CSC8503::RayQueryPathName;
    using NCL::CSC8503::SetRayQueryPath;

    constexpr RayQueryPath AllPaths[] = {RayQueryPath::Baseline, RayQueryPath::AVX2, RayQueryPath::AVX512};

    const auto SameBits = IdenticalBits;

    // Queries the world once, so that its main tree is built, then adds `extra` random objects:
    // they go to the delta tree.
    void AddDeltaObjects(RandomWorld& w, int extra, std::mt19937& rng) {
        RayCollision unused;
        w.world.RaycastClosest(Ray(Vector3(0, 0, 0), Vector3(1, 0, 0)), unused, RaycastSettings{});
        for (int i = 0; i < extra; ++i) {
            w.world.AddGameObject(Make(RandomRecipe(rng)));
            w.centres.push_back(w.world.GetObjects().back()->GetTransform().GetPosition());
        }
    }

    // Restores the path chosen at start when a test ends, pass or fail.
    struct RestorePath {
        RayQueryPath initial = ActiveRayQueryPath();
        ~RestorePath() {
            SetRayQueryPath(initial);
            NCL::CSC8503::SetBatchInterleave(NCL::CSC8503::BatchInterleave::Auto);
        }
    };

    TEST(RayQueryPath, EveryPathTheCpuSupportsIsCompiledIn) {
        EXPECT_TRUE(RayQueryPathAvailable(RayQueryPath::Baseline));
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
        // A build that lost its AVX paths would pass every other test on the baseline alone.
        EXPECT_EQ(RayQueryPathAvailable(RayQueryPath::AVX2), __builtin_cpu_supports("avx2") != 0);
        const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                            __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
        EXPECT_EQ(RayQueryPathAvailable(RayQueryPath::AVX512), avx512);
#endif
        const RestorePath restore;
        for (RayQueryPath p : AllPaths) {
            EXPECT_EQ(SetRayQueryPath(p), RayQueryPathAvailable(p)) << RayQueryPathName(p);
            if (RayQueryPathAvailable(p)) {
                EXPECT_EQ(ActiveRayQueryPath(), p);
            }
        }
    }

    // The paths available here, the baseline first.
    std::vector<RayQueryPath> AvailablePaths() {
        std::vector<RayQueryPath> paths;
        for (RayQueryPath p : AllPaths) {
            if (RayQueryPathAvailable(p)) {
                paths.push_back(p);
            }
        }
        return paths;
    }

    // Case c on every path: brute force's closest hit and hit count, and the first path's answers
    // (closest, all, and with sameAny any) bit for bit on the others; without sameAny an any hit
    // need only be one of the path's own hits, bit for bit (walks that visit children in another
    // order may find another first). hits counts the cases with a closest hit.
    void ExpectEveryPathAgrees(RandomWorld& w, const Case& c, const std::vector<RayQueryPath>& paths, int& hits,
                               bool sameAny = true) {
        RayCollision baseClosest, baseAny;
        std::vector<RayCollision> baseAll;
        bool baseFound = false, baseAnyFound = false;
        for (size_t k = 0; k < paths.size(); ++k) {
            ASSERT_TRUE(SetRayQueryPath(paths[k]));
            RayCollision closest, any;
            std::vector<RayCollision> all;
            const bool found = w.world.RaycastClosest(c.ray, closest, c.settings);
            const bool anyFound = w.world.RaycastAny(c.ray, any, c.settings);
            w.world.RaycastAll(c.ray, all, c.settings);
            const char* name = RayQueryPathName(paths[k]);
            ASSERT_EQ(found, !c.expected.empty()) << name << ": " << c.Describe();
            if (found) {
                ASSERT_TRUE(SameHit(closest, c.expected.front())) << name << ": " << c.Describe();
            }
            ASSERT_EQ(all.size(), c.expected.size()) << name << ": " << c.Describe();
            if (k == 0) {
                baseFound = found, baseAnyFound = anyFound;
                baseClosest = closest, baseAny = any, baseAll = all;
                hits += found;
                continue;
            }
            ASSERT_EQ(found, baseFound) << name;
            ASSERT_EQ(anyFound, baseAnyFound) << name;
            if (found) {
                ASSERT_TRUE(SameBits(closest, baseClosest)) << name << ": " << c.Describe();
            }
            if (anyFound && sameAny) {
                ASSERT_TRUE(SameBits(any, baseAny)) << name << " (any hit): " << c.Describe();
            } else if (anyFound) {
                ASSERT_TRUE(std::any_of(all.begin(), all.end(), [&](const RayCollision& h) { return SameBits(any, h); }))
                    << name << " (any hit): " << c.Describe();
            }
            for (size_t h = 0; h < all.size(); ++h) {
                ASSERT_TRUE(SameBits(all[h], baseAll[h])) << name << " (all hits, #" << h << "): " << c.Describe();
            }
        }
    }

    TEST(RayQueryPath, EveryPathGivesTheBaselinesAnswersBitForBit) {
        const RestorePath restore;
        const std::vector<RayQueryPath> paths = AvailablePaths();
        RecordProperty("paths", static_cast<int>(paths.size()));
        int hits = 0;
        for (unsigned seed : {7001u, 7002u, 7003u}) {
            RandomWorld w(seed, 1500);
            std::mt19937 rng(seed);
            AddDeltaObjects(w, 40, rng);
            for (int i = 0; i < 700; ++i) {
                ASSERT_NO_FATAL_FAILURE(ExpectEveryPathAgrees(w, RandomCase(w, rng), paths, hits));
            }
        }
        EXPECT_GT(hits, 700);  // the cases must exercise hits, not only misses
        RecordProperty("closest_hits", hits);
    }

    // A world past LargeStructureBytes (WorldBVH.h): the 8-lane paths walk the quantised nodes
    // (8-bit child planes, rounded outward), the baseline the full-precision ones; every path must
    // still give brute force's answers and the baseline's bit for bit (an any hit: one of its hits),
    // before and after refits.
    TEST(RayQueryPath, LargeWorld_QuantisedWalkGivesTheBaselinesAnswersBitForBit) {
        const RestorePath restore;
        const std::vector<RayQueryPath> paths = AvailablePaths();
        RandomWorld w(7101u, 30000);
        std::mt19937 rng(7101u);
        AddDeltaObjects(w, 40, rng);
        w.world.UpdateAccelerationStructure();
        ASSERT_GT(w.world.GetAccelerationStats().quantisedNodes, 0u) << "the world must be large enough for the quantised walk";
        int hits = 0;
        for (int i = 0; i < 300; ++i) {
            ASSERT_NO_FATAL_FAILURE(ExpectEveryPathAgrees(w, RandomCase(w, rng), paths, hits, false));
        }
        EXPECT_GT(hits, 100);
        // Moved and removed objects: refits, which the quantised copy follows node chain by chain.
        const auto& objects = w.world.GetObjects();
        for (int round = 0; round < 3; ++round) {
            for (int k = 0; k < 40; ++k) {
                GameObject& o = *objects[size_t(UniformInt(rng, 0, int(objects.size()) - 1))];
                o.GetTransform().SetPosition(o.GetTransform().GetPosition() + Vector3(Uniform(rng, -30.0f, 30.0f), 0, 0));
            }
            w.removed.push_back(w.world.RemoveGameObject(objects[size_t(UniformInt(rng, 0, int(objects.size()) - 1))].get()));
            w.world.UpdateAccelerationStructure();
            ASSERT_EQ(w.world.GetAccelerationStats().fullBuilds, 1u) << "the changes must be refits, not rebuilds";
            for (int i = 0; i < 100; ++i) {
                ASSERT_NO_FATAL_FAILURE(ExpectEveryPathAgrees(w, RandomCase(w, rng), paths, hits, false));
            }
        }
    }

    // The packet query (RaycastClosestBatch's runs of 16, RaycastPixels' 4x4 tiles) against
    // RaycastClosest one ray at a time, on every path: camera rays (coherent: one traversal per
    // packet), a few of them replaced by rays in other directions, then rays in every direction
    // (the packet's fallback, interleaved walks), with filters and a limited reach, through the
    // main and the delta tree.
    TEST(RayQueryPath, PacketsGiveRaycastClosestsAnswersBitForBit) {
        const RestorePath restore;
        int compared = 0, hits = 0;
        for (unsigned seed : {7101u, 7102u}) {
            RandomWorld w(seed, 1200);
            std::mt19937 rng(seed);
            AddDeltaObjects(w, 30, rng);
            NCL::CSC8503::Camera camera(-10.0f, 20.0f, Vector3(12.0f, 15.0f, 45.0f));
            const NCL::Maths::Vector2 screen(96.0f, 54.0f);
            const int width = 96, height = 54;  // partial tiles at the bottom edge (54 = 13 * 4 + 2)
            std::vector<Ray> rays;
            for (int y = 0; y < height; ++y) {
                for (int x = 0; x < width; ++x) {
                    rays.push_back(NCL::CSC8503::CollisionDetection::BuildRayFromMouse(
                        camera, NCL::Maths::Vector2(float(x) + 0.5f, float(y) + 0.5f), screen));
                }
            }
            for (int i = 0; i < 40; ++i) {  // a few incoherent packets
                rays[size_t(UniformInt(rng, 0, int(rays.size()) - 1))] = Ray(RandomPoint(rng, 30.0f), RandomUnitVector(rng));
            }
            // Then rays in every direction: no packet holds, each run of 16 is walked interleaved.
            for (int i = 0; i < 1600; ++i) {
                rays.push_back(Ray(RandomPoint(rng, 30.0f), RandomUnitVector(rng)));
            }
            for (int variant = 0; variant < 3; ++variant) {
                const RaycastSettings settings = SettingsVariant(variant, w.world);
                for (RayQueryPath p : AllPaths) {
                    if (!SetRayQueryPath(p)) {
                        continue;
                    }
                    const char* name = RayQueryPathName(p);
                    // The incoherent runs one ray at a time, then interleaved (the small world's
                    // Auto would never interleave).
                    std::vector<RayCollision> batchOut(rays.size()), pixelOut(rays.size()), interleavedOut(rays.size());
                    std::vector<uint8_t> batchHit(rays.size(), 2), pixelHit(rays.size(), 2), interleavedHit(rays.size(), 2);
                    NCL::CSC8503::SetBatchInterleave(NCL::CSC8503::BatchInterleave::Never);
                    w.world.RaycastClosestBatch(rays, batchOut, batchHit, settings, 1);
                    NCL::CSC8503::SetBatchInterleave(NCL::CSC8503::BatchInterleave::Always);
                    w.world.RaycastClosestBatch(rays, interleavedOut, interleavedHit, settings, 1);
                    NCL::CSC8503::SetBatchInterleave(NCL::CSC8503::BatchInterleave::Auto);
                    w.world.RaycastPixels(camera, screen, 0, 0, width, height, pixelOut, pixelHit, settings, 1);
                    ASSERT_EQ(pixelHit[size_t(width * height)], 2) << "RaycastPixels wrote past its rectangle";
                    for (size_t i = 0; i < rays.size(); ++i) {
                        RayCollision want;
                        const bool found = w.world.RaycastClosest(rays[i], want, settings);
                        ASSERT_EQ(batchHit[i], found ? 1 : 0) << name << " batch ray " << i;
                        ASSERT_EQ(interleavedHit[i], found ? 1 : 0) << name << " interleaved batch ray " << i;
                        if (found) {
                            ASSERT_TRUE(SameBits(batchOut[i], want)) << name << " batch ray " << i;
                            ASSERT_TRUE(SameBits(interleavedOut[i], want)) << name << " interleaved batch ray " << i;
                        }
                        ++compared;
                        hits += found;
                        if (i >= size_t(width * height)) {
                            continue;
                        }
                        const Ray pixelRay = NCL::CSC8503::CollisionDetection::BuildRayFromMouse(
                            camera, NCL::Maths::Vector2(float(i % width) + 0.5f, float(i / width) + 0.5f), screen);
                        RayCollision wantPixel;
                        const bool foundPixel = w.world.RaycastClosest(pixelRay, wantPixel, settings);
                        ASSERT_EQ(pixelHit[i], foundPixel ? 1 : 0) << name << " pixel " << i;
                        if (foundPixel) {
                            ASSERT_TRUE(SameBits(pixelOut[i], wantPixel)) << name << " pixel " << i;
                        }
                    }
                }
            }
        }
        EXPECT_GT(hits, compared / 10);  // the camera must see the world
        RecordProperty("compared", compared);
        RecordProperty("hits", hits);
    }
}
