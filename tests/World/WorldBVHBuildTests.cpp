// The world's full rebuild: objects added to an empty world (which get no delta slot, as the next
// update rebuilds everything) and changed or removed before the first query, on a world large
// enough for the multi-threaded build, still give RaycastExhaustive's answers exactly.
#include "WorldBVHTestSupport.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

namespace WorldBVHBuildTests {
    using namespace WorldBVHTestSupport;
}

TEST(WorldBVHBuild, FilledFromEmpty_ChangesBeforeTheFirstQuery_EqualExhaustive) {
    using namespace WorldBVHBuildTests;
    std::mt19937 rng(31);
    GameWorld world;
    std::vector<GameObject*> added;
    for (int i = 0; i < 12000; ++i) {
        added.push_back(AddRandom(world, rng, 80.0f));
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
            added[i]->GetTransform().SetPosition(RandomPoint(rng, 80.0f));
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
        first.push_back(AddRandom(world, rng, 30.0f));
    }
    EXPECT_EQ(Mismatches(world, rng, 30.0f, 50), 0);
    for (GameObject* o : first) {
        world.RemoveGameObject(o);
    }
    EXPECT_EQ(Mismatches(world, rng, 30.0f, 20), 0);
    // The main tree is now empty of objects: these get no delta slot until the next rebuild.
    std::vector<GameObject*> second;
    for (int i = 0; i < 400; ++i) {
        second.push_back(AddRandom(world, rng, 30.0f));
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
