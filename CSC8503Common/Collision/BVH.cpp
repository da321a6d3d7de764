#include "BVH.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

using namespace NCL::CSC8503;

namespace {
    constexpr float Inf = std::numeric_limits<float>::infinity();
    constexpr int Bins = 16;
    // Past this depth splits are medians, so the depth stays below BVH8::MaxDepth (Traverse's
    // stack bound, NodeWidth - 1 entries per level): 40 SAH levels plus at most 32 median levels,
    // each of which at least halves a range (a node's first split halves its whole range).
    constexpr int MaxSAHDepth = 40;
    static_assert(MaxSAHDepth + 32 <= BVH8::MaxDepth, "the build must stay within the traversal stack");

    uint32_t Blocks(uint32_t n) { return (n + BVH8::LeafSize - 1) / BVH8::LeafSize; }

    // A primitive during the build: its centroid, input index and box (lane 3 unused), moved as
    // the ranges are partitioned so that every pass reads memory in order. 16-byte rows, so that
    // the binning grows its boxes four lanes at a time.
    struct alignas(16) PrimRef {
        float c[3];
        uint32_t id;
        float lo[4];
        float hi[4];
        BVHBox Box() const { return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}; }
    };
}

BVHBox BVHBox::Empty() {
    return {{Inf, Inf, Inf}, {-Inf, -Inf, -Inf}};
}

void BVHBox::Grow(const BVHBox& b) {
    for (int a = 0; a < 3; ++a) {
        min[a] = std::min(min[a], b.min[a]);
        max[a] = std::max(max[a], b.max[a]);
    }
}

float BVHBox::HalfArea() const {
    if (IsEmpty()) {
        return 0.0f;
    }
    const float dx = max[0] - min[0], dy = max[1] - min[1], dz = max[2] - min[2];
    return dx * dy + dy * dz + dz * dx;
}

BVHRay BVHRay::Make(const float origin[3], const float direction[3], float margin) {
    // Ize 2013, eq. 8: with the far inverse scaled by 1 + 2 gamma(3) the computed far distance is
    // never below the exact one; gamma(n) = n eps / (1 - n eps), eps = 2^-24.
    constexpr float eps = std::numeric_limits<float>::epsilon() * 0.5f;
    constexpr float gamma3 = 3.0f * eps / (1.0f - 3.0f * eps);
    constexpr float farScale = 1.0f + 2.0f * gamma3 + 4.0f * eps;  // + a few ulps for the scale itself
    BVHRay r{};
    for (int a = 0; a < 3; ++a) {
        const float d = direction[a];
        const bool negative = std::signbit(d);
        const float inv = std::fabs(d) > 1e-30f ? 1.0f / d : (negative ? -1e30f : 1e30f);
        const float toNear = negative ? margin : -margin;  // the near plane is max for a negative d
        r.orgNear[a] = origin[a] - toNear;
        r.orgFar[a] = origin[a] + toNear;
        r.invNear[a] = inv;
        r.invFar[a] = inv * farScale;
        r.nearRow[a] = negative ? a + 3 : a;
        r.farRow[a] = negative ? a : a + 3;
    }
    return r;
}

// ---- Build -----------------------------------------------------------------------------------

struct BVH8::BuildState {
    std::vector<PrimRef> prims;
    std::vector<uint32_t>* order;
};

namespace {
    struct Range {
        uint32_t begin, end;
        BVHBox bounds;
        float area;
        uint32_t Count() const { return end - begin; }
    };
}

void BVH8::Clear() {
    nodes.clear();
    leaves.clear();
    leafParent.clear();
    leafDirty.clear();
    dirtyLeaves.clear();
    builtCost = 0.0f;
}

namespace {
    using BVHDetail::F4;

    struct Box4 {
        F4 lo = BVHDetail::Splat(Inf);
        F4 hi = BVHDetail::Splat(-Inf);
        void Grow(const PrimRef& p) {
            lo = BVHDetail::Min(lo, BVHDetail::Load(p.lo));
            hi = BVHDetail::Max(hi, BVHDetail::Load(p.hi));
        }
        void Grow(const Box4& b) {
            lo = BVHDetail::Min(lo, b.lo);
            hi = BVHDetail::Max(hi, b.hi);
        }
        BVHBox Box() const {
            alignas(16) float l[4], h[4];
            BVHDetail::Store(l, lo);
            BVHDetail::Store(h, hi);
            return {{l[0], l[1], l[2]}, {h[0], h[1], h[2]}};
        }
    };

    BVHBox BoundsOf(const PrimRef* prims, uint32_t count) {
        Box4 b;
        for (uint32_t i = 0; i < count; ++i) {
            b.Grow(prims[i]);
        }
        return b.Box();
    }

    // Splits idx[0..count) into two non-empty parts; returns the size of the first. Binned SAH on
    // centroids (Wald 2007): the plane between bins minimising A_L N_L + A_R N_R.
    // leftBox and rightBox receive the bounds of the two parts.
    uint32_t SplitRange(PrimRef* idx, uint32_t count, bool median, BVHBox& leftBox, BVHBox& rightBox) {
        float cmin[3] = {Inf, Inf, Inf}, cmax[3] = {-Inf, -Inf, -Inf};
        for (uint32_t i = 0; i < count; ++i) {
            const PrimRef& c = idx[i];
            for (int a = 0; a < 3; ++a) {
                cmin[a] = std::min(cmin[a], c.c[a]);
                cmax[a] = std::max(cmax[a], c.c[a]);
            }
        }
        int longest = 0;
        for (int a = 1; a < 3; ++a) {
            if (cmax[a] - cmin[a] > cmax[longest] - cmin[longest]) {
                longest = a;
            }
        }
        auto medianSplit = [&]() -> uint32_t {
            // Small ranges split at a multiple of the leaf size, so that they fill the fewest leaves.
            const uint32_t leavesNeeded = (count + BVH8::LeafSize - 1) / BVH8::LeafSize;
            const uint32_t mid = count <= 4 * BVH8::LeafSize ? BVH8::LeafSize * (leavesNeeded / 2) : count / 2;
            if (cmax[longest] > cmin[longest]) {
                std::nth_element(idx, idx + mid, idx + count, [&](const PrimRef& x, const PrimRef& y) {
                    return x.c[longest] < y.c[longest];
                });
            }
            leftBox = BoundsOf(idx, mid);
            rightBox = BoundsOf(idx + mid, count - mid);
            return mid;
        };
        if (median || count <= 4 * BVH8::LeafSize || !(cmax[longest] > cmin[longest])) {
            return medianSplit();
        }

        Box4 binBox[3][Bins];
        uint32_t binCount[3][Bins] = {};
        float scale[3];
        for (int a = 0; a < 3; ++a) {
            const float extent = cmax[a] - cmin[a];
            scale[a] = extent > 0.0f ? static_cast<float>(Bins) * (1.0f - 1e-6f) / extent : 0.0f;
        }
        auto binOf = [&](const PrimRef& c, int a) {
            const int b = static_cast<int>((c.c[a] - cmin[a]) * scale[a]);
            return b < 0 ? 0 : (b >= Bins ? Bins - 1 : b);
        };
        for (uint32_t i = 0; i < count; ++i) {
            const PrimRef& c = idx[i];
            const F4 lo = BVHDetail::Load(c.lo), hi = BVHDetail::Load(c.hi);
            for (int a = 0; a < 3; ++a) {
                const int b = binOf(c, a);
                binCount[a][b]++;
                binBox[a][b].lo = BVHDetail::Min(binBox[a][b].lo, lo);
                binBox[a][b].hi = BVHDetail::Max(binBox[a][b].hi, hi);
            }
        }
        float bestCost = Inf;
        int bestAxis = -1, bestSplit = 0;
        for (int a = 0; a < 3; ++a) {
            if (scale[a] == 0.0f) {
                continue;
            }
            float rightArea[Bins];
            uint32_t rightCount[Bins];
            Box4 acc;
            uint32_t n = 0;
            for (int b = Bins - 1; b > 0; --b) {
                acc.Grow(binBox[a][b]);
                n += binCount[a][b];
                rightArea[b] = acc.Box().HalfArea();
                rightCount[b] = n;
            }
            acc = Box4{};
            n = 0;
            for (int b = 0; b < Bins - 1; ++b) {
                acc.Grow(binBox[a][b]);
                n += binCount[a][b];
                if (n == 0 || rightCount[b + 1] == 0) {
                    continue;
                }
                // Counted in leaf blocks, as Embree's block SAH: a split that leaves a part of
                // 5 primitives costs two blocks, so splits fall at multiples of the leaf size.
                const float cost = acc.Box().HalfArea() * static_cast<float>(Blocks(n)) +
                                   rightArea[b + 1] * static_cast<float>(Blocks(rightCount[b + 1]));
                if (cost < bestCost) {
                    bestCost = cost;
                    bestAxis = a;
                    bestSplit = b + 1;
                }
            }
        }
        if (bestAxis < 0) {
            return medianSplit();
        }
        PrimRef* mid = std::partition(idx, idx + count, [&](const PrimRef& p) { return binOf(p, bestAxis) < bestSplit; });
        const uint32_t left = static_cast<uint32_t>(mid - idx);
        if (left == 0 || left == count) {
            return medianSplit();
        }
        // The bins hold the exact boxes of their primitives, so the parts' bounds are their unions.
        Box4 l, r;
        for (int b = 0; b < Bins; ++b) {
            (b < bestSplit ? l : r).Grow(binBox[bestAxis][b]);
        }
        leftBox = l.Box();
        rightBox = r.Box();
        return left;
    }
}

int32_t BVH8::BuildLeaf(BuildState& s, uint32_t begin, uint32_t end, uint32_t parentCode) {
    const uint32_t leafIndex = static_cast<uint32_t>(leaves.size());
    Leaf leaf;
    for (int r = 0; r < 3; ++r) {
        for (int i = 0; i < 4; ++i) {
            leaf.bounds[r][i] = Inf;
            leaf.bounds[r + 3][i] = -Inf;
        }
    }
    const uint32_t count = end - begin;
    for (uint32_t i = 0; i < 4; ++i) {
        if (i < count) {
            const uint32_t p = s.prims[begin + i].id;
            const BVHBox b = s.prims[begin + i].Box();
            for (int a = 0; a < 3; ++a) {
                leaf.bounds[a][i] = b.min[a];
                leaf.bounds[a + 3][i] = b.max[a];
            }
            s.order->push_back(p);
        } else {
            s.order->push_back(NoPrimitive);
        }
    }
    leaves.push_back(leaf);
    leafParent.push_back(parentCode);
    return ~static_cast<int32_t>(leafIndex << 3 | count);
}

int32_t BVH8::BuildNode(BuildState& s, uint32_t begin, uint32_t end, const BVHBox& bounds, uint32_t parentCode,
                        int depth) {
    Range ch[NodeWidth];
    int n = 1;
    ch[0].begin = begin;
    ch[0].end = end;
    ch[0].bounds = bounds;
    ch[0].area = ch[0].bounds.HalfArea();
    while (n < static_cast<int>(NodeWidth)) {
        int pick = -1;
        for (int i = 0; i < n; ++i) {
            if (ch[i].Count() > LeafSize && (pick < 0 || ch[i].area > ch[pick].area)) {
                pick = i;
            }
        }
        if (pick < 0) {
            break;
        }
        const Range r = ch[pick];
        BVHBox leftBox, rightBox;
        const uint32_t left = SplitRange(s.prims.data() + r.begin, r.Count(),
                                         depth > MaxSAHDepth, leftBox, rightBox);
        Range a{r.begin, r.begin + left, leftBox, 0.0f};
        Range b{r.begin + left, r.end, rightBox, 0.0f};
        a.area = a.bounds.HalfArea();
        b.area = b.bounds.HalfArea();
        ch[pick] = a;
        ch[n++] = b;
    }
    const uint32_t nodeIndex = static_cast<uint32_t>(nodes.size());
    nodes.emplace_back();
    {
        Node& node = nodes.back();
        node.parent = parentCode;
        for (uint32_t& p : node.pad) {
            p = 0;
        }
        for (int i = 0; i < static_cast<int>(NodeWidth); ++i) {
            const BVHBox b = i < n ? ch[i].bounds : BVHBox::Empty();
            for (int a = 0; a < 3; ++a) {
                node.bounds[a][i] = b.min[a];
                node.bounds[a + 3][i] = b.max[a];
            }
            node.child[i] = -1;
        }
    }
    for (int i = 0; i < n; ++i) {
        const uint32_t code = nodeIndex << 3 | static_cast<uint32_t>(i);
        const int32_t c = ch[i].Count() <= LeafSize ? BuildLeaf(s, ch[i].begin, ch[i].end, code)
                                                    : BuildNode(s, ch[i].begin, ch[i].end, ch[i].bounds, code, depth + 1);
        nodes[nodeIndex].child[i] = c;
    }
    return static_cast<int32_t>(nodeIndex);
}

void BVH8::Build(std::span<const BVHBox> boxes, std::vector<uint32_t>& order) {
    Clear();
    order.clear();
    if (boxes.empty()) {
        return;
    }
    BuildState s;
    s.order = &order;
    s.prims.resize(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) {
        const BVHBox& b = boxes[i];
        for (int a = 0; a < 3; ++a) {
            // Empty boxes sit at the origin for binning; their bounds never grow a parent.
            s.prims[i].c[a] = b.IsEmpty() ? 0.0f : 0.5f * b.min[a] + 0.5f * b.max[a];
        }
        s.prims[i].id = static_cast<uint32_t>(i);
        for (int a = 0; a < 3; ++a) {
            s.prims[i].lo[a] = b.min[a];
            s.prims[i].hi[a] = b.max[a];
        }
        s.prims[i].lo[3] = s.prims[i].hi[3] = 0.0f;
    }
    nodes.reserve(boxes.size() / 5 + 4);
    leaves.reserve(boxes.size() / 2 + 4);
    order.reserve(boxes.size() * 2 + 4);
    BuildNode(s, 0, static_cast<uint32_t>(boxes.size()), BoundsOf(s.prims.data(), static_cast<uint32_t>(s.prims.size())), NoPrimitive, 0);
    nodes.shrink_to_fit();
    leaves.shrink_to_fit();
    leafParent.shrink_to_fit();
    leafDirty.assign(leaves.size(), 0);
    builtCost = SAHCost();
}

// ---- Refit -----------------------------------------------------------------------------------

BVHBox BVH8::LeafUnion(uint32_t leaf) const {
    BVHBox b = BVHBox::Empty();
    const Leaf& l = leaves[leaf];
    for (int i = 0; i < 4; ++i) {
        for (int a = 0; a < 3; ++a) {
            b.min[a] = std::min(b.min[a], l.bounds[a][i]);
            b.max[a] = std::max(b.max[a], l.bounds[a + 3][i]);
        }
    }
    return b;
}

BVHBox BVH8::NodeUnion(uint32_t node) const {
    BVHBox b = BVHBox::Empty();
    const Node& n = nodes[node];
    for (uint32_t i = 0; i < NodeWidth; ++i) {
        for (int a = 0; a < 3; ++a) {
            b.min[a] = std::min(b.min[a], n.bounds[a][i]);
            b.max[a] = std::max(b.max[a], n.bounds[a + 3][i]);
        }
    }
    return b;
}

void BVH8::SetLane(uint32_t code, const BVHBox& b) {
    Node& n = nodes[code >> 3];
    const uint32_t lane = code & 7;
    for (int a = 0; a < 3; ++a) {
        n.bounds[a][lane] = b.min[a];
        n.bounds[a + 3][lane] = b.max[a];
    }
}

BVHBox BVH8::GetLane(uint32_t code) const {
    const Node& n = nodes[code >> 3];
    const uint32_t lane = code & 7;
    BVHBox b;
    for (int a = 0; a < 3; ++a) {
        b.min[a] = n.bounds[a][lane];
        b.max[a] = n.bounds[a + 3][lane];
    }
    return b;
}

void BVH8::SetPrimitiveBox(uint32_t slot, const BVHBox& box) {
    assert(slot < SlotCount());
    const uint32_t leaf = slot >> 2, lane = slot & 3;
    // An empty box is stored as (+inf, -inf) so that a lane union never sees it.
    const BVHBox b = box.IsEmpty() ? BVHBox::Empty() : box;
    for (int a = 0; a < 3; ++a) {
        leaves[leaf].bounds[a][lane] = b.min[a];
        leaves[leaf].bounds[a + 3][lane] = b.max[a];
    }
    if (!leafDirty[leaf]) {
        leafDirty[leaf] = 1;
        dirtyLeaves.push_back(leaf);
    }
}

void BVH8::Refit() {
    if (dirtyLeaves.empty()) {
        return;
    }
    if (dirtyLeaves.size() > leaves.size() / 8) {
        for (uint32_t l = 0; l < leaves.size(); ++l) {
            SetLane(leafParent[l], LeafUnion(l));
        }
        // Pre-order: every child has a larger index than its parent.
        for (size_t n = nodes.size(); n-- > 1;) {
            SetLane(nodes[n].parent, NodeUnion(static_cast<uint32_t>(n)));
        }
    } else {
        for (const uint32_t l : dirtyLeaves) {
            BVHBox b = LeafUnion(l);
            uint32_t code = leafParent[l];
            while (code != NoPrimitive) {
                if (GetLane(code) == b) {
                    break;  // everything above already bounds this subtree exactly
                }
                SetLane(code, b);
                const uint32_t node = code >> 3;
                b = NodeUnion(node);
                code = nodes[node].parent;
            }
        }
    }
    for (const uint32_t l : dirtyLeaves) {
        leafDirty[l] = 0;
    }
    dirtyLeaves.clear();
}

float BVH8::SAHCost() const {
    if (nodes.empty()) {
        return 0.0f;
    }
    const float rootArea = NodeUnion(0).HalfArea();
    if (!(rootArea > 0.0f)) {
        return 0.0f;
    }
    double cost = 0.0;
    for (const Node& n : nodes) {
        for (uint32_t i = 0; i < NodeWidth; ++i) {
            BVHBox b;
            for (int a = 0; a < 3; ++a) {
                b.min[a] = n.bounds[a][i];
                b.max[a] = n.bounds[a + 3][i];
            }
            const int32_t c = n.child[i];
            const double weight = c >= 0 ? 1.0 : static_cast<double>(~static_cast<uint32_t>(c) & 7u);
            cost += static_cast<double>(b.HalfArea()) * weight;
        }
    }
    return static_cast<float>(1.0 + cost / rootArea);
}

size_t BVH8::MemoryBytes() const {
    return nodes.capacity() * sizeof(Node) + leaves.capacity() * sizeof(Leaf) +
           leafParent.capacity() * sizeof(uint32_t) + leafDirty.capacity() + dirtyLeaves.capacity() * sizeof(uint32_t);
}
