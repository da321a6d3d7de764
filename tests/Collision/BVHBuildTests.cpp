// BVH8::Build on several threads: the tree must be the one the calling thread alone builds, byte
// for byte (same split decisions, nodes and leaf blocks in the same pre-order), so that every
// query gives the same answer whatever the thread count.
#include "BVH.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using NCL::CSC8503::BVH8;
using NCL::CSC8503::BVHBox;

namespace BVHBuildTests {
    float Uniform(std::mt19937& g, float lo, float hi) {
        return lo + (hi - lo) * static_cast<float>(g() >> 8) * (1.0f / 16777216.0f);
    }

    // Enough boxes for the parallel build (it runs on one thread below a few thousand), in
    // uneven clusters so that the subtrees differ in size, with runs of identical boxes (median
    // splits) and a few empty ones.
    std::vector<BVHBox> Scene(size_t n) {
        std::mt19937 g(20240611u);
        std::vector<BVHBox> boxes;
        boxes.reserve(n);
        while (boxes.size() < n) {
            const float cx = Uniform(g, -500.0f, 500.0f), cy = Uniform(g, -20.0f, 20.0f), cz = Uniform(g, -500.0f, 500.0f);
            const float spread = Uniform(g, 1.0f, 80.0f);
            const size_t cluster = 1 + g() % 3000;
            for (size_t i = 0; i < cluster && boxes.size() < n; ++i) {
                const size_t k = boxes.size();
                if (k % 997 == 0) {
                    boxes.push_back(BVHBox::Empty());
                } else if (k % 50 < 3 && k > 0) {
                    boxes.push_back(boxes[k - 1]);
                } else {
                    const float x = cx + Uniform(g, -spread, spread), y = cy + Uniform(g, -spread, spread),
                                z = cz + Uniform(g, -spread, spread), h = Uniform(g, 0.05f, 2.0f);
                    boxes.push_back({{x - h, y - h, z - h}, {x + h, y + h, z + h}});
                }
            }
        }
        return boxes;
    }

    void ExpectSameTree(const BVH8& a, const std::vector<uint32_t>& orderA, const BVH8& b,
                        const std::vector<uint32_t>& orderB) {
        ASSERT_EQ(a.NodeCount(), b.NodeCount());
        ASSERT_EQ(a.LeafCount(), b.LeafCount());
        EXPECT_EQ(0, std::memcmp(a.NodeData(), b.NodeData(), a.NodeCount() * sizeof(BVH8::Node)));
        EXPECT_EQ(0, std::memcmp(a.LeafData(), b.LeafData(), a.LeafCount() * sizeof(BVH8::Leaf)));
        EXPECT_EQ(orderA, orderB);
        EXPECT_EQ(a.BuiltSAHCost(), b.BuiltSAHCost());
    }
}

TEST(BVH8Build, TwoAndThreeThreads_SameNodesLeavesAndOrderAsOne) {
    using namespace BVHBuildTests;
    const std::vector<BVHBox> boxes = Scene(60000);
    BVH8 serial;
    std::vector<uint32_t> serialOrder;
    serial.Build(boxes, serialOrder, {1});
    std::string error;
    ASSERT_TRUE(serial.Validate(error)) << error;
    ASSERT_GT(serial.Depth(), 3);  // deep enough that the parallel build splits subtrees apart

    for (const unsigned threads : {2u, 3u}) {
        SCOPED_TRACE(threads);
        BVH8 parallel;
        std::vector<uint32_t> order;
        parallel.Build(boxes, order, {threads});
        EXPECT_TRUE(parallel.Validate(error)) << error;
        ExpectSameTree(serial, serialOrder, parallel, order);
    }
}

TEST(BVH8Build, RebuildOnTwoThreads_SameAsAFreshTree) {
    using namespace BVHBuildTests;
    // A rebuild reuses the arrays of the previous tree; nothing of it may show in the new one.
    const std::vector<BVHBox> first = Scene(30000);
    std::vector<BVHBox> second = Scene(45000);
    second.erase(second.begin(), second.begin() + 5000);
    BVH8 reused;
    std::vector<uint32_t> reusedOrder;
    reused.Build(first, reusedOrder, {2});
    reused.Build(second, reusedOrder, {2});
    BVH8 fresh;
    std::vector<uint32_t> freshOrder;
    fresh.Build(second, freshOrder, {1});
    std::string error;
    EXPECT_TRUE(reused.Validate(error)) << error;
    ExpectSameTree(fresh, freshOrder, reused, reusedOrder);
}
