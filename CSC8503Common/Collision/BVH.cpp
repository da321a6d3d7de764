#include "BVH.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

using namespace NCL::CSC8503;

namespace {
    constexpr float Inf = std::numeric_limits<float>::infinity();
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

// ---- Build (BVHBuild.cpp) ----------------------------------------------------------------------

void BVH8::Clear() {
    nodes.clear();
    leaves.clear();
    leafParent.clear();
    leafDirty.clear();
    dirtyLeaves.clear();
    builtCost = 0.0f;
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

namespace {
    // A plane of a quantised node as every traversal decodes it (the product is exact).
    float DecodePlane(float origin, unsigned q, float scale) { return origin + static_cast<float>(q) * scale; }

    // Quantises axis `a` of node n's non-empty lanes (`lanes`) into out; false when no power-of-two
    // grid of 255 steps from the lanes' smallest min reaches their largest max.
    bool QuantiseAxis(const BVH8::Node& n, unsigned lanes, int a, BVH8QuantisedNode& out) {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (unsigned i = 0; i < BVH8::NodeWidth; ++i) {
            if (lanes & (1u << i)) {
                lo = std::min(lo, n.bounds[a][i]);
                hi = std::max(hi, n.bounds[a + 3][i]);
            }
        }
        if (!(lo <= hi)) {  // no lane: nothing to hold
            out.origin[a] = 0.0f;
            out.scale[a] = 1.0f;
            for (unsigned i = 0; i < BVH8::NodeWidth; ++i) {
                out.q[a][i] = out.q[a + 3][i] = 0;
            }
            return true;
        }
        // The smallest e with 255 * 2^e >= extent (frexp: extent / 255 = m 2^k, m in [0.5, 1)),
        // then larger ones until every lane's planes hold its box in float.
        const double extent = static_cast<double>(hi) - static_cast<double>(lo);
        int e = -100;
        if (extent > 0.0) {
            int k = 0;
            const double m = std::frexp(extent / 255.0, &k);
            e = std::max(m == 0.5 ? k - 1 : k, -100);
        }
        for (; e <= 100; ++e) {
            const float scale = std::ldexp(1.0f, e);
            const double inv = std::ldexp(1.0, -e);  // exact: x * inv == x / scale
            bool ok = true;
            for (unsigned i = 0; i < BVH8::NodeWidth && ok; ++i) {
                if (!(lanes & (1u << i))) {
                    out.q[a][i] = 255;
                    out.q[a + 3][i] = 0;
                    continue;
                }
                const float mn = n.bounds[a][i], mx = n.bounds[a + 3][i];
                // floor and ceil of the offsets in grid steps, clamped to [0, 255] (the offsets
                // are >= 0: lo is the lanes' smallest min), by truncation after the clamp.
                const double ql = std::min((static_cast<double>(mn) - lo) * inv, 255.0);
                unsigned qlo = ql > 0.0 ? static_cast<unsigned>(ql) : 0u;
                while (qlo > 0 && DecodePlane(lo, qlo, scale) > mn) {
                    --qlo;
                }
                const double qh = std::min((static_cast<double>(mx) - lo) * inv, 255.0);
                unsigned qhi = qh > 0.0 ? static_cast<unsigned>(qh) : 0u;
                qhi += static_cast<double>(qhi) < qh ? 1u : 0u;
                while (qhi < 255 && DecodePlane(lo, qhi, scale) < mx) {
                    ++qhi;
                }
                ok = DecodePlane(lo, qlo, scale) <= mn && DecodePlane(lo, qhi, scale) >= mx;
                out.q[a][i] = static_cast<uint8_t>(qlo);
                out.q[a + 3][i] = static_cast<uint8_t>(qhi);
            }
            if (ok) {
                out.origin[a] = lo;
                out.scale[a] = scale;
                return true;
            }
        }
        return false;
    }
}

bool NCL::CSC8503::QuantiseNodes(const BVH8& bvh, std::vector<BVH8QuantisedNode>& out) {
    if (out.capacity() < bvh.NodeCount()) {
        out.clear();
        out.reserve(bvh.NodeCount());
        PrepareForFirstWrite(out.data(), sizeof(BVH8QuantisedNode) * bvh.NodeCount());
    }
    out.resize(bvh.NodeCount());
    const BVH8::Node* nodes = bvh.NodeData();
    for (size_t k = 0; k < out.size(); ++k) {
        if (!QuantiseNode(nodes[k], out[k])) {
            out.clear();
            return false;
        }
    }
    return true;
}

bool NCL::CSC8503::QuantiseNode(const BVH8::Node& n, BVH8QuantisedNode& q) {
    {
        unsigned lanes = 0;
        for (unsigned i = 0; i < BVH8::NodeWidth; ++i) {
            q.child[i] = n.child[i];
            const bool empty = !(n.bounds[0][i] <= n.bounds[3][i] && n.bounds[1][i] <= n.bounds[4][i] &&
                                 n.bounds[2][i] <= n.bounds[5][i]);
            lanes |= empty ? 0u : 1u << i;
        }
        q.lanes = static_cast<uint8_t>(lanes);
        for (int a = 0; a < 3; ++a) {
            if (!QuantiseAxis(n, lanes, a, q)) {
                return false;
            }
        }
    }
    return true;
}
