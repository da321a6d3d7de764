// The generic BVH8 by itself, as Box2D's test_dynamic_tree.c tests its tree: structure checked
// with Validate() after build and refit, hand-made boxes with known answers, pruning asserted
// through traversal counters, and every box a plain slab test says a ray passes is visited.
#include "BVH.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <set>
#include <vector>

using NCL::CSC8503::BVH8;
using NCL::CSC8503::BVHBox;
using NCL::CSC8503::BVHRay;

namespace BVHTests {
    BVHBox Cube(float x, float y, float z, float half) {
        return {{x - half, y - half, z - half}, {x + half, y + half, z + half}};
    }

    BVHRay MakeRay(float ox, float oy, float oz, float dx, float dy, float dz) {
        const float o[3] = {ox, oy, oz};
        const float d[3] = {dx, dy, dz};
        return BVHRay::Make(o, d, 0.0f);
    }

    // Uniform in [lo, hi) from std::mt19937's 32-bit output (fixed by the standard), 24 bits.
    float Uniform(std::mt19937& g, float lo, float hi) {
        return lo + (hi - lo) * static_cast<float>(g() >> 8) * (1.0f / 16777216.0f);
    }

    // Whether the segment [0, inf) of the ray o + t d meets the box: the slab test in double,
    // written out plainly (no shared code with the tree's four-wide test).
    bool PlainSlabHit(const BVHBox& b, const double o[3], const double d[3]) {
        double tNear = 0.0, tFar = INFINITY;
        for (int a = 0; a < 3; ++a) {
            if (d[a] == 0.0) {
                if (o[a] < b.min[a] || o[a] > b.max[a]) {
                    return false;
                }
                continue;
            }
            double t0 = (b.min[a] - o[a]) / d[a];
            double t1 = (b.max[a] - o[a]) / d[a];
            if (t0 > t1) {
                std::swap(t0, t1);
            }
            tNear = std::max(tNear, t0);
            tFar = std::min(tFar, t1);
        }
        return tNear <= tFar;
    }

    // A 16 x 16 x 16 grid of cubes of half size 0.5, 4 apart: (4i, 4j, 4k).
    std::vector<BVHBox> Grid() {
        std::vector<BVHBox> boxes;
        for (int i = 0; i < 16; ++i) {
            for (int j = 0; j < 16; ++j) {
                for (int k = 0; k < 16; ++k) {
                    boxes.push_back(Cube(4.0f * i, 4.0f * j, 4.0f * k, 0.5f));
                }
            }
        }
        return boxes;
    }

    // The input index of each slot, inverted: slot of each input.
    std::vector<uint32_t> SlotOf(const std::vector<uint32_t>& order, size_t n) {
        std::vector<uint32_t> slot(n, BVH8::NoPrimitive);
        for (uint32_t s = 0; s < order.size(); ++s) {
            if (order[s] != BVH8::NoPrimitive) {
                slot[order[s]] = s;
            }
        }
        return slot;
    }


// No boxes: valid, depth 0, and a traversal visits nothing.
TEST(BVH8, Empty_ValidAndVisitsNothing) {
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build({}, order);
    std::string error;
    EXPECT_TRUE(tree.Validate(error)) << error;
    EXPECT_EQ(tree.Depth(), 0);
    float tmax = INFINITY;
    int visits = 0;
    tree.Traverse(MakeRay(0, 0, 0, 1, 0, 0), tmax, [&](uint32_t, float&) { return ++visits, false; });
    EXPECT_EQ(visits, 0);
}

// Three unit cubes on the X axis at x = 10, 20, 30; a ray from the origin along +X enters them at
// 9.5, 19.5 and 29.5. They share one leaf block, whose slots are handed over in slot order (near
// first holds between blocks and nodes, not inside a block: FourClusters below). Closest hit
// (tmax shrunk to each entry) ends at 9.5, the box at 10; a slot is handed over only while its
// entry is within tmax.
TEST(BVH8, ThreeBoxesOnALine_NearestFirstAndTheRestPruned) {
    const std::vector<BVHBox> boxes = {Cube(30, 0, 0, 0.5f), Cube(10, 0, 0, 0.5f), Cube(20, 0, 0, 0.5f)};
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build(boxes, order);
    std::vector<uint32_t> visited;
    float tmax = INFINITY;
    tree.Traverse(MakeRay(0, 0, 0, 1, 0, 0), tmax, [&](uint32_t slot, float& t) {
        visited.push_back(order[slot]);
        const float entry = boxes[order[slot]].min[0];  // ray along +X from 0: entry = min x
        EXPECT_LE(entry, t);
        t = std::min(t, entry);
        return false;
    });
    EXPECT_FLOAT_EQ(tmax, 9.5f);
    EXPECT_NE(std::find(visited.begin(), visited.end(), 1u), visited.end());  // the box at x = 10

    // Without shrinking, all three are visited.
    visited.clear();
    tmax = INFINITY;
    tree.Traverse(MakeRay(0, 0, 0, 1, 0, 0), tmax, [&](uint32_t slot, float&) {
        visited.push_back(order[slot]);
        return false;
    });
    std::sort(visited.begin(), visited.end());
    EXPECT_EQ(visited, (std::vector<uint32_t>{0u, 1u, 2u}));
}

// Build over the 4096-cube grid: every input in exactly one slot, the structure valid, the depth
// within MaxDepth.
TEST(BVH8, Grid_EachPrimitiveInExactlyOneSlotAndValid) {
    const std::vector<BVHBox> boxes = Grid();
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build(boxes, order);
    std::vector<int> seen(boxes.size(), 0);
    for (const uint32_t i : order) {
        if (i != BVH8::NoPrimitive) {
            ASSERT_LT(i, boxes.size());
            ++seen[i];
        }
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
    EXPECT_EQ(order.size(), tree.SlotCount());
    std::string error;
    EXPECT_TRUE(tree.Validate(error)) << error;
    EXPECT_GE(tree.Depth(), 2);
    EXPECT_LE(tree.Depth(), BVH8::MaxDepth);
}

// Near first between nodes: 64 cubes in four clusters of 16 along +X (at x = 100, 200, 300, 400),
// so the clusters sit in different subtrees; a ray along +X through all of them, closest hit,
// visits only cubes of the first cluster.
TEST(BVH8, FourClusters_NearestSubtreeFirst) {
    std::vector<BVHBox> boxes;
    for (int c = 4; c >= 1; --c) {
        for (int i = 0; i < 16; ++i) {
            boxes.push_back(Cube(100.0f * c + 2.0f * (i % 4), 2.0f * (i / 4), 0, 0.5f));
        }
    }
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build(boxes, order);
    float tmax = INFINITY;
    std::vector<float> xs;
    tree.Traverse(MakeRay(0, 0, 0, 1, 0, 0), tmax, [&](uint32_t slot, float& t) {
        const BVHBox& b = boxes[order[slot]];
        xs.push_back(b.min[0] + 0.5f);
        if (b.min[1] <= 0 && b.max[1] >= 0) {  // on the ray's line y = z = 0
            t = std::min(t, b.min[0]);
        }
        return false;
    });
    EXPECT_FLOAT_EQ(tmax, 99.5f);
    ASSERT_FALSE(xs.empty());
    EXPECT_TRUE(std::all_of(xs.begin(), xs.end(), [](float x) { return x < 150.0f; }));
}

// A ray at y = 1000, above the grid (which spans y in [-0.5, 60.5]), misses the root's children:
// one node tested, no leaf, no primitive.
TEST(BVH8, RayThroughEmptySpace_TestsOnlyTheRoot) {
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build(Grid(), order);
    BVH8::TraversalCounters counters;
    float tmax = INFINITY;
    tree.TraverseCounted(MakeRay(-10, 1000, 30, 1, 0, 0), tmax, [](uint32_t, float&) { return false; }, counters);
    EXPECT_EQ(counters.nodes, 1u);
    EXPECT_EQ(counters.leaves, 0u);
    EXPECT_EQ(counters.primitives, 0u);
}

// A ray straight down onto the corner cube (0, 60, 0) of the top layer, closest hit: after the
// first hit at distance 100 - 60.5 = 39.5 everything below is pruned. It tests a few leaf blocks
// on its way down, not the column of 16 cubes under it, let alone the grid.
TEST(BVH8, ClosestHitDownOntoTheGrid_PrunesAlmostEverything) {
    const std::vector<BVHBox> boxes = Grid();
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build(boxes, order);
    BVH8::TraversalCounters counters;
    float tmax = INFINITY;
    std::set<uint32_t> tested;
    tree.TraverseCounted(MakeRay(0, 100, 0, 0, -1, 0), tmax, [&](uint32_t slot, float& t) {
        tested.insert(order[slot]);
        const BVHBox& b = boxes[order[slot]];
        if (b.min[0] <= 0 && b.max[0] >= 0 && b.min[2] <= 0 && b.max[2] >= 0) {
            t = std::min(t, 100.0f - b.max[1]);  // entry through the top face
        }
        return false;
    }, counters);
    EXPECT_FLOAT_EQ(tmax, 39.5f);
    EXPECT_LE(counters.primitives, 8u);
    EXPECT_LE(counters.leaves, 4u);
    EXPECT_LE(counters.nodes, static_cast<uint32_t>(2 * tree.Depth()));
}

// Random boxes and rays: every box the plain slab test says the ray passes is visited (the tree
// never prunes a box it should not), and the traversal visits no padding slot.
TEST(BVH8, RandomBoxes_EveryPassedBoxIsVisited) {
    std::mt19937 g(7);
    std::vector<BVHBox> boxes;
    for (int i = 0; i < 3000; ++i) {
        const float x = Uniform(g, -100, 100), y = Uniform(g, -100, 100), z = Uniform(g, -100, 100);
        const float hx = Uniform(g, 0.1f, 5), hy = Uniform(g, 0.1f, 5), hz = Uniform(g, 0.1f, 5);
        boxes.push_back({{x - hx, y - hy, z - hz}, {x + hx, y + hy, z + hz}});
    }
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build(boxes, order);
    for (int r = 0; r < 300; ++r) {
        const double o[3] = {Uniform(g, -150, 150), Uniform(g, -150, 150), Uniform(g, -150, 150)};
        double d[3] = {Uniform(g, -1, 1), Uniform(g, -1, 1), Uniform(g, -1, 1)};
        if (r % 10 == 0) {
            d[r % 3] = 0.0;  // axis-parallel components too
        }
        const BVHRay ray = MakeRay(static_cast<float>(o[0]), static_cast<float>(o[1]), static_cast<float>(o[2]),
                                   static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2]));
        const double df[3] = {static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2])};
        std::set<uint32_t> visited;
        float tmax = INFINITY;
        tree.Traverse(ray, tmax, [&](uint32_t slot, float&) {
            EXPECT_NE(order[slot], BVH8::NoPrimitive);
            visited.insert(order[slot]);
            return false;
        });
        for (uint32_t i = 0; i < boxes.size(); ++i) {
            if (PlainSlabHit(boxes[i], o, df)) {
                EXPECT_TRUE(visited.count(i)) << "ray " << r << " passes box " << i << " but it was pruned";
            }
        }
    }
}

// Moving boxes and refitting keeps the tree valid; Validate refuses a tree with a refit pending.
// Scattering half the boxes degrades the SAH cost; a rebuild over the moved boxes is not worse
// than the refitted tree.
TEST(BVH8, RefitAndRebuild_ValidAndRebuildNotWorse) {
    std::vector<BVHBox> boxes = Grid();
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build(boxes, order);
    const float built = tree.SAHCost();
    EXPECT_FLOAT_EQ(tree.BuiltSAHCost(), built);
    const std::vector<uint32_t> slotOf = SlotOf(order, boxes.size());

    std::mt19937 g(11);
    for (size_t i = 0; i < boxes.size(); i += 2) {
        boxes[i] = Cube(Uniform(g, -500, 500), Uniform(g, -500, 500), Uniform(g, -500, 500), 0.5f);
        tree.SetPrimitiveBox(slotOf[i], boxes[i]);
    }
    std::string error;
    EXPECT_FALSE(tree.Validate(error));
    EXPECT_NE(error.find("since the last Refit()"), std::string::npos) << error;
    tree.Refit();
    EXPECT_TRUE(tree.Validate(error)) << error;
    const float refitted = tree.SAHCost();
    EXPECT_GT(refitted, built);

    BVH8 rebuilt;
    std::vector<uint32_t> order2;
    rebuilt.Build(boxes, order2);
    EXPECT_TRUE(rebuilt.Validate(error)) << error;
    EXPECT_LE(rebuilt.SAHCost(), refitted);
}

// 10000 identical boxes (every centroid equal: no SAH split separates them) still build a valid
// tree within the depth the traversal stack holds.
TEST(BVH8, IdenticalBoxes_DepthWithinStackBound) {
    const std::vector<BVHBox> boxes(10000, Cube(1, 2, 3, 1.0f));
    BVH8 tree;
    std::vector<uint32_t> order;
    tree.Build(boxes, order);
    std::string error;
    EXPECT_TRUE(tree.Validate(error)) << error;
    EXPECT_LE(tree.Depth(), BVH8::MaxDepth);
    int visits = 0;
    float tmax = INFINITY;
    tree.Traverse(MakeRay(1, 2, -10, 0, 0, 1), tmax, [&](uint32_t, float&) { return ++visits, false; });
    EXPECT_EQ(visits, 10000);
}
}

// BVHRay::Make against its contract written out plainly, one branch per case: per axis the near
// plane is max for a negative (or -0) component, the origin moves by the margin away from the
// near plane for the near distances and towards it for the far ones, a component at most
// TinyDirection in magnitude inverts to +-HugeInverse with its sign, and the far inverse is the
// inverse times FarScale. Bit for bit, on random directions with zero, -0, tiny and huge parts.
TEST(BVHRay, Make_BitForBitItsContractWrittenOut) {
    std::mt19937 rng(4401u);
    auto unit = [&rng]() { return BVHTests::Uniform(rng, -1.0f, 1.0f); };
    const float specials[] = {0.0f, -0.0f, 1e-31f, -1e-31f, 1e-30f, -1e-30f, 2e-30f, 1e30f, -3e-5f};
    auto bits = [](float f) {
        uint32_t u;
        std::memcpy(&u, &f, sizeof u);
        return u;
    };
    for (int i = 0; i < 20000; ++i) {
        float origin[3], direction[3];
        for (int a = 0; a < 3; ++a) {
            origin[a] = unit() * 1000.0f;
            direction[a] = (i % 4 == 0 && a == i % 3) ? specials[(i / 4) % 9] : unit();
        }
        const float margin = std::fabs(unit()) * 1e-3f;
        const NCL::CSC8503::BVHRay r = NCL::CSC8503::BVHRay::Make(origin, direction, margin);
        for (int a = 0; a < 3; ++a) {
            const float d = direction[a];
            const bool negative = std::signbit(d);
            float inv;
            if (std::fabs(d) > NCL::CSC8503::BVHRay::TinyDirection) {
                inv = 1.0f / d;
            } else if (negative) {
                inv = -NCL::CSC8503::BVHRay::HugeInverse;
            } else {
                inv = NCL::CSC8503::BVHRay::HugeInverse;
            }
            const float orgNear = negative ? origin[a] - margin : origin[a] + margin;
            const float orgFar = negative ? origin[a] + margin : origin[a] - margin;
            ASSERT_EQ(bits(r.invNear[a]), bits(inv)) << "ray " << i << " axis " << a << " d " << d;
            ASSERT_EQ(bits(r.invFar[a]), bits(inv * NCL::CSC8503::BVHRay::FarScale)) << "ray " << i << " axis " << a;
            ASSERT_EQ(bits(r.orgNear[a]), bits(orgNear)) << "ray " << i << " axis " << a;
            ASSERT_EQ(bits(r.orgFar[a]), bits(orgFar)) << "ray " << i << " axis " << a;
            ASSERT_EQ(r.nearRow[a], negative ? a + 3 : a) << "ray " << i << " axis " << a;
            ASSERT_EQ(r.farRow[a], negative ? a : a + 3) << "ray " << i << " axis " << a;
        }
    }
}
