// The world's full rebuild: objects added to an empty world (which get no delta slot, as the next
// update rebuilds everything) and changed or removed before the first query, on a world large
// enough for the multi-threaded build, still give RaycastExhaustive's answers exactly.
#include "AABBVolume.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "OBBVolume.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "Sampler.h"
#include "SphereVolume.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

namespace WorldBVHBuildTests {
    using NCL::CSC8503::AABBVolume;
    using NCL::CSC8503::GameObject;
    using NCL::CSC8503::GameWorld;
    using NCL::CSC8503::OBBVolume;
    using NCL::CSC8503::Ray;
    using NCL::CSC8503::RayCollision;
    using NCL::CSC8503::RaycastMode;
    using NCL::CSC8503::RaycastSettings;
    using NCL::CSC8503::SphereVolume;
    using NCL::Maths::Uniform;
    using NCL::Maths::UniformInt;
    using NCL::Maths::Vector3;

    Vector3 Point(std::mt19937& rng, float e) { return {Uniform(rng, -e, e), Uniform(rng, -e, e), Uniform(rng, -e, e)}; }

    GameObject* Add(GameWorld& world, std::mt19937& rng, float extent) {
        auto o = std::make_unique<GameObject>();
        const float s = Uniform(rng, 0.2f, 1.5f);
        switch (UniformInt(rng, 0, 3)) {
            case 0: o->SetBoundingVolume(std::make_unique<SphereVolume>(s)); break;
            case 1: o->SetBoundingVolume(std::make_unique<AABBVolume>(Vector3(s, 0.5f * s, s))); break;
            case 2: o->SetBoundingVolume(std::make_unique<OBBVolume>(Vector3(s, s, 0.3f * s))); break;
            default: break;  // no volume: parked
        }
        o->GetTransform().SetPosition(Point(rng, extent));
        return world.AddGameObject(std::move(o));
    }

    bool Identical(const RayCollision& a, const RayCollision& b) {
        return a.node == b.node && std::memcmp(&a.rayDistance, &b.rayDistance, sizeof(float)) == 0 &&
               std::memcmp(&a.collidedAt, &b.collidedAt, sizeof(Vector3)) == 0 &&
               std::memcmp(&a.normal, &b.normal, sizeof(Vector3)) == 0;
    }

    // Closest and all for `count` rays from inside the cloud against the reference.
    int Mismatches(const GameWorld& world, std::mt19937& rng, float extent, int count) {
        int bad = 0;
        for (int i = 0; i < count; ++i) {
            Vector3 d = Point(rng, 1.0f);
            if (d.Length() < 1e-3f) {
                d = Vector3(1, 0, 0);
            }
            const Ray r(Point(rng, extent), d.Normalised());
            RaycastSettings s;
            std::vector<RayCollision> ref, refAll, all;
            world.RaycastExhaustive(r, s, RaycastMode::Closest, ref);
            world.RaycastExhaustive(r, s, RaycastMode::All, refAll);
            RayCollision c;
            const bool hit = world.RaycastClosest(r, c, s);
            world.RaycastAll(r, all, s);
            bool ok = hit == !ref.empty() && (!hit || Identical(c, ref[0])) && all.size() == refAll.size();
            for (size_t k = 0; ok && k < all.size(); ++k) {
                ok = Identical(all[k], refAll[k]);
            }
            bad += ok ? 0 : 1;
        }
        return bad;
    }
}

TEST(WorldBVHBuild, FilledFromEmpty_ChangesBeforeTheFirstQuery_EqualExhaustive) {
    using namespace WorldBVHBuildTests;
    std::mt19937 rng(31);
    GameWorld world;
    std::vector<GameObject*> added;
    for (int i = 0; i < 12000; ++i) {
        added.push_back(Add(world, rng, 80.0f));
    }
    // Before any update: removals, a parked object given a volume, one losing its volume, moves.
    for (size_t i = 0; i < added.size(); i += 7) {
        world.RemoveGameObject(added[i]);
        added[i] = nullptr;
    }
    for (size_t i = 1; i < added.size(); i += 11) {
        if (!added[i]) {
            continue;
        }
        if (added[i]->GetBoundingVolume()) {
            added[i]->GetTransform().SetPosition(Point(rng, 80.0f));
        } else {
            added[i]->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        }
    }
    added[2]->SetBoundingVolume(nullptr);
    // A few that cannot be boxed (a huge position: non-finite bounds), tested by every ray.
    for (size_t i = 3; i < added.size(); i += 4000) {  // none of these was removed (i % 7 != 0)
        if (!added[i]->GetBoundingVolume()) {
            added[i]->SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
        }
        added[i]->GetTransform().SetPosition(Vector3(3e38f, 0.0f, 0.0f));
    }
    EXPECT_EQ(Mismatches(world, rng, 80.0f, 300), 0);
    const auto stats = world.GetAccelerationStats();
    EXPECT_EQ(stats.fullBuilds, 1u);
    EXPECT_EQ(stats.deltaObjects, 0u);
    EXPECT_EQ(stats.alwaysObjects, 3u);
}

TEST(WorldBVHBuild, EverythingRemovedThenRefilled_EqualsExhaustive) {
    using namespace WorldBVHBuildTests;
    std::mt19937 rng(32);
    GameWorld world;
    std::vector<GameObject*> first;
    for (int i = 0; i < 300; ++i) {
        first.push_back(Add(world, rng, 30.0f));
    }
    EXPECT_EQ(Mismatches(world, rng, 30.0f, 50), 0);
    for (GameObject* o : first) {
        world.RemoveGameObject(o);
    }
    EXPECT_EQ(Mismatches(world, rng, 30.0f, 20), 0);
    // The main tree is now empty of objects: these get no delta slot until the next rebuild.
    std::vector<GameObject*> second;
    for (int i = 0; i < 400; ++i) {
        second.push_back(Add(world, rng, 30.0f));
    }
    for (size_t i = 0; i < second.size(); i += 5) {
        world.RemoveGameObject(second[i]);
    }
    EXPECT_EQ(Mismatches(world, rng, 30.0f, 200), 0);
    // Removing all of them again leaves nothing behind.
    for (size_t i = 0; i < second.size(); ++i) {
        if (i % 5 != 0) {
            world.RemoveGameObject(second[i]);
        }
    }
    EXPECT_EQ(Mismatches(world, rng, 30.0f, 20), 0);
    EXPECT_EQ(world.GetAccelerationStats().mainObjects + world.GetAccelerationStats().deltaObjects, 0u);
}
