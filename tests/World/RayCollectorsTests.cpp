// The fast path's query filter and collectors (RayCollectors.h) by themselves: the filter against
// a table of layer / mask / ignore / active cases, written out by hand; the collectors' tie rule
// (lower world ID) and order, fed hits in every order.
#include "GameObject.h"
#include "RayCollectors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

namespace RayCollectorsTests {
    using namespace NCL::CSC8503;

    RayCollision Hit(float distance, float marker) {
        RayCollision c;
        c.rayDistance = distance;
        c.collidedAt = NCL::Maths::Vector3(marker, 0.0f, 0.0f);  // tells hits apart
        return c;
    }

    // What a slot copies of an object (WorldBVH): the layer bit when active, else 0.
    uint32_t FilterBits(int layer, bool active) { return active ? LayerBit(layer) : 0u; }


// Each row: the object's layer and active flag, the query's mask, whether the object is on the
// ignore list, and whether the filter must let it through.
TEST(RayQueryFilter, TableOfCases) {
    struct Row {
        int layer;
        bool active;
        LayerMask mask;
        bool ignored;
        bool passes;
    };
    const std::array<Row, 12> rows = {{
        {0, true, AllLayers, false, true},
        {0, false, AllLayers, false, false},                    // inactive: never
        {2, true, DefaultRaycastLayers, false, false},          // IgnoreRaycast is out of the default mask
        {2, true, AllLayers, false, true},
        {5, true, LayerBit(5), false, true},
        {5, true, LayerBit(4) | LayerBit(6), false, false},     // neighbours' bits only
        {31, true, LayerBit(31), false, true},                  // the top bit
        {31, true, AllLayers & ~LayerBit(31), false, false},
        {7, true, AllLayers, true, false},                      // ignored
        {7, false, AllLayers, true, false},
        {0, true, 0u, false, false},                            // empty mask: nothing
        {9, true, LayerBit(9), false, true},
    }};
    GameObject self("self"), other("other");
    for (size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        RaycastSettings settings;
        settings.layerMask = r.mask;
        settings.ignore = {&other};
        if (r.ignored) {
            settings.ignore.push_back(&self);
        }
        const RayQueryFilter filter(settings);
        EXPECT_EQ(filter.Passes(FilterBits(r.layer, r.active), &self), r.passes) << "row " << i;
    }
}

// Two hits at the same distance: the lower world ID wins, offered in either order; a nearer hit
// wins over both, and the early-out distance follows the best.
TEST(ClosestHitCollector, TieGoesToLowerWorldIDInEitherOrder) {
    for (const bool lowFirst : {true, false}) {
        ClosestHitCollector c(100.0f);
        EXPECT_FLOAT_EQ(c.EarlyOutDistance(), 100.0f);
        if (lowFirst) {
            c.AddHit(Hit(10.0f, 3.0f), 3);
            c.AddHit(Hit(10.0f, 8.0f), 8);
        } else {
            c.AddHit(Hit(10.0f, 8.0f), 8);
            c.AddHit(Hit(10.0f, 3.0f), 3);
        }
        ASSERT_TRUE(c.HadHit());
        EXPECT_FLOAT_EQ(c.Hit().collidedAt.x, 3.0f) << (lowFirst ? "low first" : "high first");
        EXPECT_FLOAT_EQ(c.EarlyOutDistance(), 10.0f);
        c.AddHit(Hit(9.0f, 12.0f), 12);
        EXPECT_FLOAT_EQ(c.Hit().collidedAt.x, 12.0f);
        EXPECT_FALSE(c.ShouldEarlyOut());
    }
}

TEST(AnyHitCollector, StopsAtTheFirstHit) {
    AnyHitCollector c(50.0f);
    EXPECT_FALSE(c.HadHit());
    EXPECT_FALSE(c.ShouldEarlyOut());
    c.AddHit(Hit(30.0f, 1.0f), 4);
    EXPECT_TRUE(c.HadHit());
    EXPECT_TRUE(c.ShouldEarlyOut());
    EXPECT_FLOAT_EQ(c.Hit().rayDistance, 30.0f);
}

// Hits offered in every order of five (three at distance 2, ids 9, 1, 5): sorted by distance,
// then world ID, always the same.
TEST(AllHitCollector, SortedByDistanceThenWorldID) {
    std::vector<std::pair<float, int>> in = {{2.0f, 9}, {1.0f, 7}, {2.0f, 1}, {3.0f, 0}, {2.0f, 5}};
    std::sort(in.begin(), in.end());
    do {
        AllHitCollector c(10.0f);
        for (const auto& [d, id] : in) {
            c.AddHit(Hit(d, static_cast<float>(id)), id);
        }
        std::vector<RayCollision> out;
        c.AppendSorted(out);
        std::vector<int> ids;
        for (const RayCollision& h : out) {
            ids.push_back(static_cast<int>(h.collidedAt.x));
        }
        EXPECT_EQ(ids, (std::vector<int>{7, 1, 5, 9, 0}));
    } while (std::next_permutation(in.begin(), in.end()));
}
}
