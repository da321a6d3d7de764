// The accelerated world queries against the reference loop: random worlds of every volume type
// (0 to 5000 objects), incoherent rays, camera rays over a pixel grid, rays from inside objects,
// rays grazing spheres and lying in box faces, each with every filter; RaycastClosest, RaycastAny
// and RaycastAll must give what RaycastExhaustive gives, exactly (same objects, bit-identical
// distances, points and normals). NCL_BVH_TEST_RAYS scales the ray counts (default 1).
#include "AABBVolume.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "Layers.h"
#include "OBBVolume.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "SphereVolume.h"
#include "Support/RandomScene.h"
#include "WorldTestNames.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace WorldBVHTests {
    using namespace WorldTestNames;

    using RandomScene::Chance;
    using RandomScene::RandomOrientation;
    using RandomScene::RandomUnitVector;
    using RandomScene::RayScale;
    using RandomScene::Scaled;
    using RandomScene::VolumeKind;

    // Mostly random directions, some along axes or in axis planes (zero components).
    Vector3 RandomDirection(std::mt19937& rng) {
        Vector3 d = RandomUnitVector(rng);
        if (Chance(rng, 0.1f)) {
            d[UniformInt(rng, 0, 2)] = 0.0f;
        }
        if (Chance(rng, 0.05f)) {
            const int a = UniformInt(rng, 0, 2);
            d = Vector3();
            d[a] = Chance(rng, 0.5f) ? 1.0f : -1.0f;
        }
        return d;
    }

    struct WorldSpec {
        int count = 0;
        float extent = 50.0f;  // objects in [-extent, extent]^3 (y scaled by flatness)
        float flatness = 1.0f;
        Vector3 offset;        // added to every position (far from the origin)
        float sizeLo = 0.3f, sizeHi = 3.0f;
    };

    // A world of spheres, AABBs, OBBs, capsules and meshes, with some exact duplicates (distance ties),
    // objects without a volume, inactive objects and objects on random layers.
    void Populate(GameWorld& world, std::mt19937& rng, const WorldSpec& spec) {
        GameObject* previous = nullptr;
        for (int i = 0; i < spec.count; ++i) {
            auto o = std::make_unique<GameObject>();
            const VolumeKind kind = RandomScene::RandomKind(rng, RandomScene::kSolidKinds);
            if (previous && Chance(rng, 0.05f)) {
                // An exact copy of the previous object: same volume kind and size, same transform.
                o->SetBoundingVolume(RandomScene::CopyVolume(previous->GetBoundingVolume()));
                o->GetTransform() = previous->GetTransform();
            } else {
                if (!Chance(rng, 0.03f)) {
                    o->SetBoundingVolume(RandomScene::RandomVolume(rng, kind, spec.sizeLo, spec.sizeHi));
                }
                const Vector3 p(Uniform(rng, -spec.extent, spec.extent),
                                Uniform(rng, -spec.extent, spec.extent) * spec.flatness,
                                Uniform(rng, -spec.extent, spec.extent));
                o->GetTransform().SetPosition(p + spec.offset).SetOrientation(RandomOrientation(rng));
            }
            o->SetActive(!Chance(rng, 0.05f));
            o->SetLayer(Chance(rng, 0.8f) ? 0 : UniformInt(rng, 0, 31));
            previous = world.AddGameObject(std::move(o));
        }
    }

    std::string Describe(const Ray& r, const RaycastSettings& s) {
        std::ostringstream o;
        o.precision(9);
        const Vector3& p = r.GetPosition();
        const Vector3& d = r.GetDirection();
        o << "ray (" << p.x << ", " << p.y << ", " << p.z << ") dir (" << d.x << ", " << d.y << ", " << d.z
          << ") maxDistance " << s.maxDistance << " mask 0x" << std::hex << s.layerMask << std::dec << " ignore "
          << s.ignore.size() << " hitFromInside " << s.hitFromInside;
        return o.str();
    }

    bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }
    bool SameBits(const Vector3& a, const Vector3& b) { return SameBits(a.x, b.x) && SameBits(a.y, b.y) && SameBits(a.z, b.z); }
    bool Identical(const RayCollision& a, const RayCollision& b) {
        return a.node == b.node && SameBits(a.rayDistance, b.rayDistance) && SameBits(a.collidedAt, b.collidedAt) &&
               SameBits(a.normal, b.normal);
    }

    // Counts what one comparison checked, and stops reporting after a few failures.
    struct Tally {
        long rays = 0;
        long hits = 0;
        int failures = 0;
    };

    // One ray, one settings: closest, any and all against the reference. Returns false on a mismatch.
    bool Compare(const GameWorld& world, const Ray& r, const RaycastSettings& s, Tally& tally) {
        ++tally.rays;
        std::vector<RayCollision> refClosest, refAll, refAny;
        world.RaycastExhaustive(r, s, RaycastMode::Closest, refClosest);
        world.RaycastExhaustive(r, s, RaycastMode::All, refAll);
        world.RaycastExhaustive(r, s, RaycastMode::Any, refAny);

        RayCollision closest;
        const bool gotClosest = world.RaycastClosest(r, closest, s);
        RayCollision any;
        const bool gotAny = world.RaycastAny(r, any, s);
        std::vector<RayCollision> all;
        world.RaycastAll(r, all, s);

        bool ok = gotClosest == !refClosest.empty() && (!gotClosest || Identical(closest, refClosest[0]));
        ok = ok && gotAny == !refAny.empty();
        if (ok && gotAny) {
            // Any: a genuine hit, one of the objects the reference's all-hits list has, exactly.
            ok = std::any_of(refAll.begin(), refAll.end(), [&](const RayCollision& c) { return Identical(c, any); });
        }
        ok = ok && all.size() == refAll.size();
        for (size_t i = 0; ok && i < all.size(); ++i) {
            ok = Identical(all[i], refAll[i]);
        }
        tally.hits += gotClosest ? 1 : 0;
        if (!ok && ++tally.failures <= 5) {
            ADD_FAILURE() << Describe(r, s) << ": closest " << gotClosest << "/" << refClosest.size() << " any "
                          << gotAny << "/" << refAny.size() << " all " << all.size() << "/" << refAll.size()
                          << (gotClosest && !refClosest.empty()
                                  ? " distances " + std::to_string(closest.rayDistance) + " vs " +
                                        std::to_string(refClosest[0].rayDistance)
                                  : std::string());
        }
        return ok;
    }

    // The filter variants every ray is tried with.
    std::vector<RaycastSettings> SettingsFor(const GameWorld& world, std::mt19937& rng, const Ray& r) {
        std::vector<RaycastSettings> out;
        out.emplace_back();  // defaults
        RaycastSettings inside;
        inside.hitFromInside = true;
        inside.layerMask = AllLayers;
        out.push_back(inside);
        RaycastSettings masked;
        masked.layerMask = static_cast<uint32_t>(rng()) | LayerBit(UniformInt(rng, 0, 31));
        masked.hitFromInside = Chance(rng, 0.5f);
        out.push_back(masked);
        // Ignore the nearest objects (what the default query would hit first) and a random one.
        RaycastSettings ignore;
        ignore.layerMask = AllLayers;
        std::vector<RayCollision> all;
        world.RaycastExhaustive(r, ignore, RaycastMode::All, all);
        for (size_t i = 0; i < all.size() && i < 2; ++i) {
            ignore.ignore.push_back(static_cast<const GameObject*>(all[i].node));
        }
        if (world.GetObjectCount() > 0) {
            ignore.ignore.push_back(world.GetObjects()[size_t(UniformInt(rng, 0, int(world.GetObjectCount()) - 1))].get());
        }
        out.push_back(ignore);
        // maxDistance exactly at a hit (inclusive), just below it, and random.
        RaycastSettings range;
        range.layerMask = AllLayers;
        if (!all.empty()) {
            range.maxDistance = all[size_t(UniformInt(rng, 0, int(all.size()) - 1))].rayDistance;
            out.push_back(range);
            range.maxDistance = std::nextafter(range.maxDistance, -1.0f);
            out.push_back(range);
        }
        range.maxDistance = Uniform(rng, 0.0f, 60.0f);
        out.push_back(range);
        return out;
    }

    // Rays of every kind over the world: incoherent, from inside objects, grazing spheres, lying in
    // box faces, and camera rays through a pixel grid.
    std::vector<Ray> MakeRays(const GameWorld& world, std::mt19937& rng, const WorldSpec& spec, int count) {
        std::vector<Ray> rays;
        const auto objects = world.GetObjects();
        auto randomObject = [&]() -> const GameObject* {
            return objects.empty() ? nullptr : objects[size_t(UniformInt(rng, 0, int(objects.size()) - 1))].get();
        };
        const float e = spec.extent * 1.3f;
        for (int i = 0; i < count; ++i) {
            const int kind = UniformInt(rng, 0, 9);
            const GameObject* o = randomObject();
            if (kind <= 3 || !o) {
                const Vector3 p(Uniform(rng, -e, e), Uniform(rng, -e, e) * spec.flatness, Uniform(rng, -e, e));
                rays.emplace_back(p + spec.offset, RandomDirection(rng));
            } else if (kind <= 5) {
                // From inside (at the centre or near it).
                const Vector3 c = o->GetTransform().GetPosition();
                rays.emplace_back(c + RandomUnitVector(rng) * Uniform(rng, 0.0f, 0.2f), RandomDirection(rng));
            } else if (kind == 6 || kind == 7) {
                // Grazing: tangent to a sphere around the object's centre (the object's own sphere
                // when it is one), started some way back along the tangent.
                const Vector3 c = o->GetTransform().GetPosition();
                float radius = 1.0f;
                if (const auto* v = o->GetBoundingVolume(); v && v->type == NCL::CSC8503::VolumeType::Sphere) {
                    radius = static_cast<const SphereVolume*>(v)->GetRadius();
                }
                const Vector3 n = RandomUnitVector(rng);
                Vector3 t = Vector3::Cross(n, RandomUnitVector(rng));
                if (t.Length() < 1e-3f) {
                    t = Vector3::Cross(n, Vector3(1, 0, 0));
                }
                t = t.Normalised();
                const Vector3 touch = c + n * radius;
                rays.emplace_back(touch - t * Uniform(rng, 0.0f, 20.0f), t);
            } else if (kind == 8) {
                // In the plane of a box face (AABB: exactly axis-aligned), along the face.
                const Vector3 c = o->GetTransform().GetPosition();
                Vector3 h(1, 1, 1);
                if (const auto* v = o->GetBoundingVolume(); v && v->type == NCL::CSC8503::VolumeType::AABB) {
                    h = static_cast<const AABBVolume*>(v)->GetHalfDimensions();
                }
                const int a = UniformInt(rng, 0, 2);
                Vector3 p = c;
                p[a] += Chance(rng, 0.5f) ? h[a] : -h[a];
                Vector3 d;
                const int b = (a + UniformInt(rng, 1, 2)) % 3;
                d[b] = Chance(rng, 0.5f) ? 1.0f : -1.0f;
                if (Chance(rng, 0.5f)) {
                    d[3 - a - b] = Uniform(rng, -1.0f, 1.0f);
                }
                p[b] -= d[b] * (h[b] + Uniform(rng, 0.0f, 5.0f));
                rays.emplace_back(p, d);
            } else {
                // Aimed at an object's centre from outside.
                const Vector3 c = o->GetTransform().GetPosition();
                const Vector3 from = c + RandomUnitVector(rng) * Uniform(rng, 3.0f, 40.0f);
                rays.emplace_back(from, c - from);
            }
        }
        return rays;
    }

    void RunWorld(unsigned seed, const WorldSpec& spec, int rayCount, Tally& tally) {
        std::mt19937 rng(seed);
        GameWorld world;
        Populate(world, rng, spec);
        const std::vector<Ray> rays = MakeRays(world, rng, spec, rayCount);
        for (const Ray& r : rays) {
            for (const RaycastSettings& s : SettingsFor(world, rng, r)) {
                Compare(world, r, s, tally);
            }
        }
    }

    int RaysFor(int objects) {
        // Keeps the reference loop's work per world roughly constant.
        return Scaled(std::clamp(800000 / (objects + 100), 40, 3000));
    }

    // ---- Random worlds ------------------------------------------------------------------------

    TEST(WorldBVH, RandomWorldsOfEveryVolume_MatchExhaustiveExactly) {
        Tally tally;
        unsigned seed = 1;
        for (const int n : {0, 1, 2, 3, 4, 5, 7, 16, 17, 50, 200, 1000, 5000}) {
            WorldSpec spec;
            spec.count = n;
            spec.extent = 10.0f + std::cbrt(static_cast<float>(n)) * 4.0f;
            RunWorld(seed++, spec, RaysFor(n), tally);
        }
        EXPECT_EQ(tally.failures, 0);
        EXPECT_GT(tally.hits, tally.rays / 20);
        std::printf("[ bvh      ] %ld ray queries, %ld closest hits\n", tally.rays, tally.hits);
    }

    TEST(WorldBVH, FlatDenseAndFarFromOrigin_MatchExhaustiveExactly) {
        Tally tally;
        WorldSpec flat;
        flat.count = 2000;
        flat.extent = 100.0f;
        flat.flatness = 0.1f;
        flat.sizeLo = 0.5f;
        flat.sizeHi = 2.5f;
        RunWorld(101, flat, RaysFor(flat.count), tally);

        WorldSpec dense;  // heavily overlapping objects
        dense.count = 1500;
        dense.extent = 8.0f;
        RunWorld(102, dense, RaysFor(dense.count), tally);

        WorldSpec far;  // at 1e4 and 1e5 from the origin: rounding of the boxes and the ray margin
        far.count = 600;
        far.offset = Vector3(1e4f, -3e3f, 2e4f);
        RunWorld(103, far, RaysFor(far.count), tally);
        far.offset = Vector3(-1e5f, 5e4f, 1e5f);
        RunWorld(104, far, RaysFor(far.count), tally);

        WorldSpec tiny;  // millimetre objects
        tiny.count = 800;
        tiny.extent = 0.05f;
        tiny.sizeLo = 1e-4f;
        tiny.sizeHi = 3e-3f;
        RunWorld(105, tiny, RaysFor(tiny.count), tally);
        EXPECT_EQ(tally.failures, 0);
    }

    // Every object at one point (centroids all equal: the median split), and rays through it.
    TEST(WorldBVH, AllObjectsAtOnePoint_MatchExhaustive) {
        std::mt19937 rng(7);
        GameWorld world;
        for (int i = 0; i < 300; ++i) {
            auto o = std::make_unique<GameObject>();
            o->SetBoundingVolume(RandomScene::RandomVolume(rng, VolumeKind(i % RandomScene::kAnalyticKinds), 0.2f, 3.0f));
            o->GetTransform().SetPosition(Vector3(5, 5, 5)).SetOrientation(RandomOrientation(rng));
            world.AddGameObject(std::move(o));
        }
        Tally tally;
        for (int i = 0; i < Scaled(400); ++i) {
            const Ray r(Vector3(5, 5, 5) + RandomUnitVector(rng) * Uniform(rng, 0.0f, 10.0f), RandomDirection(rng));
            for (const RaycastSettings& s : SettingsFor(world, rng, r)) {
                Compare(world, r, s, tally);
            }
        }
        EXPECT_EQ(tally.failures, 0);
    }

    // Objects the tree cannot box (NaN or infinite position, negative or infinite sizes) are
    // tested by every ray, as the reference loop tests them.
    TEST(WorldBVH, UnboundableObjects_AreStillTestedLikeTheReference) {
        std::mt19937 rng(8);
        GameWorld world;
        WorldSpec spec;
        spec.count = 200;
        Populate(world, rng, spec);
        const float inf = std::numeric_limits<float>::infinity();
        const float nan = std::numeric_limits<float>::quiet_NaN();
        auto add = [&](std::unique_ptr<NCL::CSC8503::CollisionVolume> v, const Vector3& p) {
            auto o = std::make_unique<GameObject>();
            o->SetBoundingVolume(std::move(v));
            o->GetTransform().SetPosition(p);
            world.AddGameObject(std::move(o));
        };
        add(std::make_unique<SphereVolume>(2.0f), Vector3(nan, 0, 0));
        add(std::make_unique<SphereVolume>(-2.0f), Vector3(3, 3, 3));
        add(std::make_unique<SphereVolume>(inf), Vector3(0, 50, 0));
        add(std::make_unique<AABBVolume>(Vector3(-1, 2, 2)), Vector3(-4, 0, 1));
        add(std::make_unique<AABBVolume>(Vector3(1, 1, 1)), Vector3(inf, 0, 0));
        add(std::make_unique<OBBVolume>(Vector3(1, inf, 1)), Vector3(0, 0, 9));
        add(std::make_unique<CapsuleVolume>(1.0f, -0.5f), Vector3(2, -3, 4));
        Tally tally;
        for (const Ray& r : MakeRays(world, rng, spec, Scaled(500))) {
            for (const RaycastSettings& s : SettingsFor(world, rng, r)) {
                Compare(world, r, s, tally);
            }
        }
        EXPECT_EQ(tally.failures, 0);
    }

    // Coherent primary rays: BuildRayFromMouse over a pixel grid, from cameras around the world.
    TEST(WorldBVH, CameraRaysOverAPixelGrid_MatchExhaustive) {
        std::mt19937 rng(9);
        GameWorld world;
        WorldSpec spec;
        spec.count = 1500;
        spec.extent = 60.0f;
        Populate(world, rng, spec);
        Tally tally;
        const Vector2 screen(160, 90);
        const int step = std::max(1, static_cast<int>(4 / RayScale()));
        for (int cam = 0; cam < 4; ++cam) {
            Camera c(Uniform(rng, -40.0f, 10.0f), Uniform(rng, 0.0f, 360.0f), RandomUnitVector(rng) * 90.0f);
            for (int y = 0; y < 90; y += step) {
                for (int x = 0; x < 160; x += step) {
                    const Ray r = CD::BuildRayFromMouse(c, Vector2(x + 0.5f, y + 0.5f), screen);
                    RaycastSettings s;
                    s.hitFromInside = (x + y) % 2 == 0;
                    Compare(world, r, s, tally);
                }
            }
        }
        EXPECT_EQ(tally.failures, 0);
        EXPECT_GT(tally.hits, 0);
    }

    // Invalid rays and bad max distances hit nothing, through every query.
    TEST(WorldBVH, InvalidRaysAndRanges_HitNothing) {
        std::mt19937 rng(10);
        GameWorld world;
        WorldSpec spec;
        spec.count = 100;
        Populate(world, rng, spec);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        Tally tally;
        for (const Ray& r : {Ray(), Ray(Vector3(0, 0, 0), Vector3(0, 0, 0)), Ray(Vector3(nan, 0, 0), Vector3(1, 0, 0))}) {
            Compare(world, r, RaycastSettings{}, tally);
        }
        for (const float m : {-1.0f, nan, 0.0f}) {
            RaycastSettings s;
            s.maxDistance = m;
            s.hitFromInside = true;
            Compare(world, Ray(Vector3(0, 0, 0), Vector3(1, 0.2f, 0)), s, tally);
        }
        EXPECT_EQ(tally.failures, 0);
    }
}
