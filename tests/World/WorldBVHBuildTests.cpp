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

// Boxes spread over [-1e4, 1e4] and far from the origin (1e6), points (zero extent) and emptied
// slots: every quantised child box (BVH.h, BVH8QuantisedNode) decodes to a box that holds the
// node's own child box, within two grid steps per plane, and exactly the non-empty lanes are live.
TEST(WorldBVHBuild, QuantisedNodes_HoldEveryChildBoxWithinTwoSteps) {
    using NCL::CSC8503::BVH8;
    using NCL::CSC8503::BVH8QuantisedNode;
    using NCL::CSC8503::BVHBox;
    std::mt19937 rng(77);
    std::vector<BVHBox> boxes;
    for (int i = 0; i < 6000; ++i) {
        const float spread = i % 3 == 0 ? 10000.0f : 50.0f;
        const float offset = i % 5 == 0 ? 1e6f : 0.0f;
        const float half = i % 7 == 0 ? 0.0f : NCL::Maths::Uniform(rng, 0.01f, 3.0f);
        BVHBox b;
        for (int a = 0; a < 3; ++a) {
            const float c = offset + NCL::Maths::Uniform(rng, -spread, spread);
            b.min[a] = c - half;
            b.max[a] = c + half;
        }
        boxes.push_back(b);
    }
    BVH8 bvh;
    std::vector<uint32_t> order;
    bvh.Build(boxes, order);
    for (uint32_t s = 0; s < bvh.SlotCount(); s += 9) {
        bvh.SetPrimitiveBox(s, BVHBox::Empty());
    }
    bvh.Refit();
    std::vector<BVH8QuantisedNode> q;
    ASSERT_TRUE(NCL::CSC8503::QuantiseNodes(bvh, q));
    ASSERT_EQ(q.size(), bvh.NodeCount());
    int live = 0;
    for (size_t k = 0; k < q.size(); ++k) {
        const BVH8::Node& n = bvh.NodeData()[k];
        for (uint32_t i = 0; i < BVH8::NodeWidth; ++i) {
            ASSERT_EQ(q[k].child[i], n.child[i]);
            const bool empty = !(n.bounds[0][i] <= n.bounds[3][i] && n.bounds[1][i] <= n.bounds[4][i] &&
                                 n.bounds[2][i] <= n.bounds[5][i]);
            ASSERT_EQ((q[k].lanes >> i) & 1u, empty ? 0u : 1u) << "node " << k << " lane " << i;
            if (empty) {
                continue;
            }
            ++live;
            for (int a = 0; a < 3; ++a) {
                const float s = q[k].scale[a];
                const float lo = q[k].origin[a] + static_cast<float>(q[k].q[a][i]) * s;
                const float hi = q[k].origin[a] + static_cast<float>(q[k].q[a + 3][i]) * s;
                ASSERT_LE(lo, n.bounds[a][i]) << "node " << k << " lane " << i << " axis " << a;
                ASSERT_GE(hi, n.bounds[a + 3][i]) << "node " << k << " lane " << i << " axis " << a;
                ASSERT_LE(n.bounds[a][i] - lo, 2.0f * s) << "node " << k << " lane " << i << " axis " << a;
                ASSERT_LE(hi - n.bounds[a + 3][i], 2.0f * s) << "node " << k << " lane " << i << " axis " << a;
            }
        }
    }
    EXPECT_GT(live, 1000);
}
