#pragma once
// A wide bounding volume hierarchy over axis-aligned boxes, for ray queries. It knows nothing of
// objects or shapes: the caller builds it over boxes (world objects, triangles of a mesh), stores
// its primitives in the slot order the build returns, and traverses with a callback that tests one
// slot. The traversal loop is BVHTraverse.inl, compiled again per instruction set by the world
// query (World/Query/QueryPathUnit.inl) and the mesh query (TriangleMeshPathUnit.inl);
// BVH8::Traverse is its portable copy.
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#if defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#include <emmintrin.h>
#define NCL_BVH_SSE2 1
#endif

namespace NCL::CSC8503 {
    // An axis-aligned box; min > max on some axis means empty.
    struct BVHBox {
        float min[3];
        float max[3];

        static BVHBox Empty();
        void Grow(const BVHBox& b);
        bool IsEmpty() const { return !(min[0] <= max[0] && min[1] <= max[1] && min[2] <= max[2]); }
        // Half the surface area (the SAH weight); 0 for an empty box.
        float HalfArea() const;
        bool operator==(const BVHBox&) const = default;
    };

    // A ray prepared once for traversal: per axis the origin moved by the margin towards the near
    // and the far plane, the inverse direction (a zero component becomes +-1e30, keeping its sign,
    // so no 0 * inf arises), the far inverse rounded up, and which bound is the near plane. A box,
    // grown by the margin, is passed when it overlaps [0, tmax] of the ray as computed in floating
    // point with the far distances rounded up (Ize, "Robust BVH Ray Traversal", JCGT 2013: the
    // far inverse scaled by 1 + 2 gamma(3)), so no box the ray touches is missed.
    struct BVHRay {
        float orgNear[3];
        float orgFar[3];
        float invNear[3];
        float invFar[3];
        int nearRow[3];  // row of the node bounds (0-2 min, 3-5 max) that is the near plane per axis
        int farRow[3];

        // `origin` and `direction` finite, direction non-zero (it need not be unit length: the
        // distances are then in units of |direction|). margin >= 0 grows every box tested.
        static BVHRay Make(const float origin[3], const float direction[3], float margin);

        // Make's constants, for its copies that prepare several rays at once (they must agree bit
        // for bit): a direction component of magnitude at most TinyDirection has inverse
        // +-HugeInverse (its sign kept); the far inverse is the inverse times FarScale, 1 + 2
        // gamma(3) (Ize 2013, eq. 8; gamma(n) = n eps / (1 - n eps), eps = 2^-24) plus a few ulps
        // for the scale itself, so that a computed far distance is never below the exact one.
        static constexpr float TinyDirection = 1e-30f;
        static constexpr float HugeInverse = 1e30f;
        static constexpr float RoundingEps = std::numeric_limits<float>::epsilon() * 0.5f;
        static constexpr float FarScale =
            1.0f + 2.0f * (3.0f * RoundingEps / (1.0f - 3.0f * RoundingEps)) + 4.0f * RoundingEps;
    };

    // Inline, so that each query path compiles it with the walk it feeds.
    inline BVHRay BVHRay::Make(const float origin[3], const float direction[3], float margin) {
        // Without branches: the direction signs of incoherent rays are random, and three
        // mispredicted sign tests cost more than the rest of the preparation. Every quantity is
        // computed and then selected, so the division by a zero component is taken and discarded.
        BVHRay r;
        for (int a = 0; a < 3; ++a) {
            const float d = direction[a];
            const int negative = std::signbit(d) ? 1 : 0;
            const float quotient = 1.0f / d;
            const float inv = std::fabs(d) > TinyDirection ? quotient : std::copysign(HugeInverse, d);
            // The origin moved by the margin with d's sign for the near planes, against it for the
            // far ones: every box, in effect, grown by the margin.
            const float toNear = std::copysign(margin, d);
            r.orgNear[a] = origin[a] + toNear;
            r.orgFar[a] = origin[a] - toNear;
            r.invNear[a] = inv;
            r.invFar[a] = inv * FarScale;
            r.nearRow[a] = a + 3 * negative;
            r.farRow[a] = a + 3 - 3 * negative;
        }
        return r;
    }

    // For a large array about to be written in full for the first time (its memory possibly
    // fresh from the kernel): on Linux, asks for transparent huge pages over it and maps all of
    // its pages in one call (MADV_HUGEPAGE, MADV_POPULATE_WRITE) instead of a page fault per
    // 4 KiB written; the contents are unchanged. A no-op elsewhere and for small arrays.
    void PrepareForFirstWrite(const void* p, size_t bytes);

    // How BVH8::Build works (outside the class, so that it can be a default argument there).
    struct BVHBuildOptions {
        // Threads that may work on the build, the calling one included (0: hardware concurrency).
        // Builds under a few thousand boxes use the calling thread only. The tree is the same,
        // byte for byte, whatever the count.
        unsigned threads = 1;
    };

    // NodeWidth = 8 children per inner node, their boxes as structure-of-arrays floats slab-tested
    // four lanes at a time (Wald et al., "Getting Rid of Packets", 2008; Embree's BVH8); leaves are
    // blocks of LeafSize = 4 primitive boxes in the same layout. Empty lanes hold an empty box
    // (+inf, -inf) and are never passed. Nodes are stored in depth-first pre-order.
    class BVH8 {
    public:
        static constexpr uint32_t LeafSize = 4;
        static constexpr uint32_t NodeWidth = 8;  // children per inner node, tested 4 at a time
        static constexpr uint32_t NoPrimitive = 0xFFFFFFFFu;

        struct alignas(64) Node {
            float bounds[6][NodeWidth];  // [min x, min y, min z, max x, max y, max z][child]
            // >= 0: an inner node; < 0: ~(leafIndex << 3 | count), count 0 for an empty lane.
            int32_t child[NodeWidth];
            uint32_t parent;  // (parent node << 3 | lane), NoPrimitive for the root
            uint32_t pad[7];
        };
        static_assert(NodeWidth % 4 == 0 && NodeWidth <= 8, "lanes are tested four at a time; lane codes hold 3 bits");
        static_assert(sizeof(Node) == 256, "four cache lines: bounds (3), children and parent (1)");
        struct alignas(32) Leaf {
            float bounds[6][4];  // the primitives' boxes, as Node::bounds
        };
        static_assert(sizeof(Leaf) == 96, "a leaf block is a line and a half");

        // Deepest tree a traversal's fixed stack holds; the build keeps every tree within it
        // (BVHBuild.h: SAH splits, then medians).
        static constexpr int MaxDepth = 80;
        // One entry of a traversal's stack: a child still to visit and the distance the ray
        // enters its box.
        struct StackEntry {
            int32_t ref;  // as Node::child
            float t;
        };
        // Entries every traversal's stack holds: each level leaves at most NodeWidth - 1 behind.
        static constexpr int StackSize = (NodeWidth - 1) * MaxDepth + 8;

        // What one traversal did (TraverseCounted): nodes whose children were box-tested, leaf
        // blocks box-tested, and primitive slots handed to the callback.
        struct TraversalCounters {
            uint32_t nodes = 0;
            uint32_t leaves = 0;
            uint32_t primitives = 0;
        };

        using BuildOptions = BVHBuildOptions;

        // Builds over boxes[0..n) by top-down binned SAH (Wald, "On fast Construction of SAH-based
        // Bounding Volume Hierarchies", 2007; 16 bins per axis over the centroids, 8 for ranges of
        // at most 64 boxes), each node made NodeWidth wide by splitting its largest child; medians
        // on the longest centroid axis for ranges of at most 4 * LeafSize, degenerate or deep
        // ones, at a multiple of LeafSize for the small. Empty boxes are allowed (they are never
        // hit) but cost a slot; boxes must be finite otherwise. `order` receives, for each primitive slot s in
        // [0, SlotCount()), the input index laid out there, or NoPrimitive for a padding slot.
        // Traversal reports slots, so callers store their primitives in slot order.
        void Build(std::span<const BVHBox> boxes, std::vector<uint32_t>& order, const BuildOptions& options = {});
        void Clear();
        bool IsEmpty() const { return nodes.empty(); }
        // 4 per leaf block: primitives plus padding.
        uint32_t SlotCount() const { return static_cast<uint32_t>(leaves.size() * 4); }

        // Replaces the box of one slot (it stays empty until set, for padding slots); its ancestors
        // are brought up to date by the next Refit(). An empty box removes the slot from queries.
        void SetPrimitiveBox(uint32_t slot, const BVHBox& box);
        // Refits the ancestors of every slot changed since the last refit or build: per changed
        // leaf, up the parent chain until a box comes out unchanged; past an eighth of the leaves,
        // one bottom-up pass over the whole tree instead.
        void Refit();
        // Surface area heuristic cost, normalised by the root's area: sum over child lanes of
        // area(lane) / area(root) times 1 for an inner node or the primitive count for a leaf.
        float SAHCost() const;
        // SAHCost() right after the last Build().
        float BuiltSAHCost() const { return builtCost; }
        // Bytes held by the tree (nodes, leaf blocks, parent links, bookkeeping).
        size_t MemoryBytes() const;
        size_t NodeCount() const { return nodes.size(); }
        size_t LeafCount() const { return leaves.size(); }
        // The arrays Traverse walks (node 0 is the root), for traversals compiled apart, such as
        // the world query's per-instruction-set paths (World/Query/QueryPathTable.h).
        const Node* NodeData() const { return nodes.data(); }
        const Leaf* LeafData() const { return leaves.data(); }
        // The leaf blocks changed since the last Refit() (SetPrimitiveBox), and the (node << 3 | lane)
        // that refers to a leaf block: what a copy of the nodes needs to follow a refit.
        std::span<const uint32_t> PendingRefitLeaves() const { return dirtyLeaves; }
        uint32_t LeafParentLink(uint32_t leaf) const { return leafParent[leaf]; }

        // Checks the structure (Box2D's b2DynamicTree_Validate): nodes in pre-order with parent
        // links that point back, every lane's box holding its child's boxes, every leaf block
        // reached by exactly one lane, lanes without a child empty, depth within MaxDepth, no
        // refit pending. True when all hold; otherwise false with the first failure in `error`.
        // Meant for tests and debugging, after Build() or Refit().
        bool Validate(std::string& error) const;
        // Node levels on the deepest path: 1 when the root's children are all leaf blocks, 0 when
        // empty.
        int Depth() const;

        // Visits, nearest box first, every primitive slot whose box the ray passes within
        // [0, tmax]: fn(uint32_t slot, float& tmax) -> bool. The callback may shrink tmax (closest
        // hit: boxes entered beyond it are skipped from then on; a box entered exactly at tmax is
        // still visited) and returns true to stop the traversal (any hit). Returns true when
        // stopped. Visiting order among boxes with the same entry distance is unspecified.
        template <class Fn>
        bool Traverse(const BVHRay& ray, float& tmax, Fn&& fn) const {
            return Traverse(ray, tmax, fn, [](uint32_t, uint32_t) {});
        }
        // As above; pre(uint32_t firstSlot, uint32_t count) is called for a leaf block's slots as
        // soon as the ray passes the block's box in its parent (before the block is tested), so
        // that the caller can start loading the slots' data.
        template <class Fn, class Pre>
        bool Traverse(const BVHRay& ray, float& tmax, Fn&& fn, Pre&& pre) const {
            return TraverseImpl<false>(ray, tmax, fn, pre, nullptr);
        }
        // As Traverse, adding what it did to `counters` (so a test can assert pruning).
        template <class Fn>
        bool TraverseCounted(const BVHRay& ray, float& tmax, Fn&& fn, TraversalCounters& counters) const {
            return TraverseImpl<true>(ray, tmax, fn, [](uint32_t, uint32_t) {}, &counters);
        }

    private:
        template <bool Count, class Fn, class Pre>
        bool TraverseImpl(const BVHRay& ray, float& tmax, Fn&& fn, Pre&& pre, TraversalCounters* counters) const;

        BVHBox LeafUnion(uint32_t leaf) const;
        BVHBox NodeUnion(uint32_t node) const;
        void SetLane(uint32_t code, const BVHBox& b);
        BVHBox GetLane(uint32_t code) const;

        std::vector<Node> nodes;
        std::vector<Leaf> leaves;
        std::vector<uint32_t> leafParent;  // (node << 3 | lane) of each leaf
        std::vector<uint8_t> leafDirty;
        std::vector<uint32_t> dirtyLeaves;
        float builtCost = 0.0f;
    };

    // A BVH8 inner node in two cache lines instead of four: each child box quantised to 8 bits per
    // plane on a power-of-two grid anchored at the node's own box (Ylitie, Karras and Laine,
    // "Efficient Incoherent Ray Traversal on GPUs Through Compressed Wide BVHs", 2017). A plane
    // decodes as origin + float(q) * scale in float, the product exact (so the same fused or not);
    // every decoded box holds the box it stands for, so a walk over these nodes visits every child
    // the full-precision walk would, and perhaps a few more. Node i stands for BVH8 node i, with
    // the same child references (leaf blocks stay the BVH8's).
    struct alignas(64) BVH8QuantisedNode {
        float origin[3];
        float scale[3];                        // powers of two
        uint8_t q[6][BVH8::NodeWidth];         // rows as BVH8::Node::bounds: min x, y, z, max x, y, z
        int32_t child[BVH8::NodeWidth];        // as BVH8::Node::child
        uint8_t lanes = 0;                     // bit i: lane i has a non-empty box (the others never pass)
    };
    static_assert(sizeof(BVH8QuantisedNode) == 128, "two cache lines");

    // Quantises every inner node of `bvh` into `out` (resized to its node count). False, with `out`
    // empty, when some node's boxes span more than the grid reaches (coordinates beyond about
    // 1e30): walk the BVH8's own nodes then.
    bool QuantiseNodes(const BVH8& bvh, std::vector<BVH8QuantisedNode>& out);
    // Quantises one node (QuantiseNodes' rule); false when its boxes span more than the grid reaches.
    bool QuantiseNode(const BVH8::Node& n, BVH8QuantisedNode& out);

    // ---- Traversal, inline so the callback inlines --------------------------------------------

    namespace BVHDetail {
#if NCL_BVH_SSE2
        struct F4 {
            __m128 v;
        };
        inline F4 Load(const float* p) { return {_mm_load_ps(p)}; }
        inline F4 Splat(float x) { return {_mm_set1_ps(x)}; }
        inline F4 Sub(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
        inline F4 Mul(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
        // a NaN in `a` gives `b` (MINPS/MAXPS return the second operand when unordered).
        inline F4 Min(F4 a, F4 b) { return {_mm_min_ps(a.v, b.v)}; }
        inline F4 Max(F4 a, F4 b) { return {_mm_max_ps(a.v, b.v)}; }
        inline int LessEqualMask(F4 a, F4 b) { return _mm_movemask_ps(_mm_cmple_ps(a.v, b.v)); }
        inline void Store(float* p, F4 a) { _mm_store_ps(p, a.v); }
#else
        struct F4 {
            float v[4];
        };
        inline F4 Load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
        inline F4 Splat(float x) { return {{x, x, x, x}}; }
        inline F4 Sub(F4 a, F4 b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2], a.v[3] - b.v[3]}}; }
        inline F4 Mul(F4 a, F4 b) { return {{a.v[0] * b.v[0], a.v[1] * b.v[1], a.v[2] * b.v[2], a.v[3] * b.v[3]}}; }
        inline F4 Min(F4 a, F4 b) {
            F4 r;
            for (int i = 0; i < 4; ++i) r.v[i] = a.v[i] < b.v[i] ? a.v[i] : b.v[i];
            return r;
        }
        inline F4 Max(F4 a, F4 b) {
            F4 r;
            for (int i = 0; i < 4; ++i) r.v[i] = a.v[i] > b.v[i] ? a.v[i] : b.v[i];
            return r;
        }
        inline int LessEqualMask(F4 a, F4 b) {
            int m = 0;
            for (int i = 0; i < 4; ++i) m |= (a.v[i] <= b.v[i]) ? (1 << i) : 0;
            return m;
        }
        inline void Store(float* p, F4 a) {
            for (int i = 0; i < 4; ++i) p[i] = a.v[i];
        }
#endif

        // The ray's splatted constants.
        struct RayLanes {
            F4 orgNear[3], orgFar[3], invNear[3], invFar[3];
            int nearRow[3], farRow[3];
            explicit RayLanes(const BVHRay& r) {
                for (int a = 0; a < 3; ++a) {
                    orgNear[a] = Splat(r.orgNear[a]);
                    orgFar[a] = Splat(r.orgFar[a]);
                    invNear[a] = Splat(r.invNear[a]);
                    invFar[a] = Splat(r.invFar[a]);
                    nearRow[a] = r.nearRow[a];
                    farRow[a] = r.farRow[a];
                }
            }
            // Slab test of four boxes (rows of `b` `stride` floats apart) against [0, tmax]: bit i
            // set when box i is passed, its entry distance in tNear[i] (16-byte aligned rows).
            int Test(const float* b, size_t stride, float tmax, float* tNear) const {
                const F4 n0 = Mul(Sub(Load(b + nearRow[0] * stride), orgNear[0]), invNear[0]);
                const F4 n1 = Mul(Sub(Load(b + nearRow[1] * stride), orgNear[1]), invNear[1]);
                const F4 n2 = Mul(Sub(Load(b + nearRow[2] * stride), orgNear[2]), invNear[2]);
                const F4 f0 = Mul(Sub(Load(b + farRow[0] * stride), orgFar[0]), invFar[0]);
                const F4 f1 = Mul(Sub(Load(b + farRow[1] * stride), orgFar[1]), invFar[1]);
                const F4 f2 = Mul(Sub(Load(b + farRow[2] * stride), orgFar[2]), invFar[2]);
                const F4 tn = Max(n0, Max(n1, Max(n2, Splat(0.0f))));
                const F4 tf = Min(f0, Min(f1, Min(f2, Splat(tmax))));
                Store(tNear, tn);
                return LessEqualMask(tn, tf);
            }
            // The Lanes interface of BVHTraverse.inl: two four-lane tests per node, full-precision
            // nodes only.
            static constexpr bool VisitSetBits = false;
            static constexpr bool QuantisedNodes = false;
            uint32_t TestNode(const BVH8::Node& n, float tmax, float* tNear) const {
                uint32_t mask = 0;
                for (uint32_t h = 0; h < BVH8::NodeWidth; h += 4) {
                    mask |= static_cast<uint32_t>(Test(&n.bounds[0][h], BVH8::NodeWidth, tmax, tNear + h)) << h;
                }
                return mask;
            }
            uint32_t TestLeaf(const BVH8::Leaf& l, float tmax, float* tNear) const {
                return static_cast<uint32_t>(Test(&l.bounds[0][0], 4, tmax, tNear));
            }
        };
    }

#include "BVHTraverse.inl"

    template <bool Count, class Fn, class Pre>
    bool BVH8::TraverseImpl(const BVHRay& ray, float& tmax, Fn&& fn, Pre&& pre, TraversalCounters* counters) const {
        return TraverseBVH8<BVHDetail::RayLanes, Count>(*this, ray, tmax, fn, pre, counters);
    }
}
