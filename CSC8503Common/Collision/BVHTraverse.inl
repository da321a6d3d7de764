// BVH8's traversal loop, written once. No include guard: BVH.h includes it into NCL::CSC8503
// (BVH8::Traverse), and each path of the world query (World/Query/QueryPathUnit.inl) and of the
// mesh query (TriangleMeshPathUnit.inl) again into its own namespace inside its target region,
// compiled for that instruction set.
//
// Lanes is the instruction set's slab test of one ray:
//   explicit Lanes(const BVHRay&);
//   uint32_t TestNode(const BVH8::Node&, float tmax, float tNear[8]) const;  // bit i: lane i passed
//   uint32_t TestLeaf(const BVH8::Leaf&, float tmax, float tNear[4]) const;
//   static constexpr bool QuantisedNodes;  // whether it also has TestNode(const BVH8QuantisedNode&, ...)
// with the contract of BVHDetail::RayLanes::Test (entry distance in tNear, 32-byte aligned), and
//   static constexpr bool VisitSetBits;
// how the passed lanes past a node's first two are walked (in lane order either way): true, from
// set bit to set bit (count trailing zeros); false, stepping through the lanes.

// Starts loading a child (a node of `nodes`, or a leaf block of bvh) into the cache.
template <class NodeT>
inline void BVH8PrefetchChild(const BVH8& bvh, const NodeT* nodes, int32_t ref) {
#if NCL_BVH_SSE2
    const char* p = ref >= 0 ? reinterpret_cast<const char*>(nodes + static_cast<uint32_t>(ref))
                             : reinterpret_cast<const char*>(bvh.LeafData() + ((~static_cast<uint32_t>(ref)) >> 3));
    _mm_prefetch(p, _MM_HINT_T0);
    _mm_prefetch(p + 64, _MM_HINT_T0);
    if (ref >= 0) {
        for (size_t line = 2; line * 64 < sizeof(NodeT); ++line) {
            _mm_prefetch(p + 64 * line, _MM_HINT_T0);
        }
    }
#else
    (void)bvh, (void)nodes, (void)ref;
#endif
}
inline void BVH8PrefetchChild(const BVH8& bvh, int32_t ref) { (BVH8PrefetchChild)(bvh, bvh.NodeData(), ref); }

// Inserts e into list[0..count) kept in descending t (the nearest last, popped first); every
// traversal here orders a node's passed children so.
inline void InsertDescending(BVH8::StackEntry* list, int& count, const BVH8::StackEntry& e) {
    int j = count++;
    while (j > 0 && list[j - 1].t < e.t) {
        list[j] = list[j - 1];
        --j;
    }
    list[j] = e;
}

// BVH8::Traverse's contract (BVH.h) over `nodes`, bvh's own or their quantised copy (node i for
// node i); counters may be null unless Count.
template <class Lanes, bool Count, class NodeT, class Fn, class Pre>
bool TraverseNodes(const BVH8& bvh, const NodeT* const nodes, const BVHRay& ray, float& tmax, Fn&& fn, Pre&& pre,
                   BVH8::TraversalCounters* counters) {
    if (bvh.IsEmpty()) {
        return false;
    }
    constexpr uint32_t Width = BVH8::NodeWidth;
    using Entry = BVH8::StackEntry;
    Entry stack[BVH8::StackSize];
    int sp = 0;
    const Lanes lanes(ray);
    const BVH8::Leaf* const leaves = bvh.LeafData();
    alignas(32) float tn[Width];
    int32_t ref = 0;
    for (;;) {
        if (ref >= 0) {
            const NodeT& node = nodes[static_cast<uint32_t>(ref)];
            if constexpr (Count) {
                ++counters->nodes;
            }
            uint32_t mask = lanes.TestNode(node, tmax, tn);
            if (mask != 0) {
                // Near child first, as Embree's BVHNNodeTraverser1Hit: one passed lane is descended
                // into without touching the stack; of two, the farther is pushed; more are pushed
                // and sorted, farthest first, and the nearest popped.
                auto take = [&](uint32_t i) {
                    const int32_t child = node.child[i];
                    (BVH8PrefetchChild)(bvh, nodes, child);  // parenthesised: no ADL, this namespace's copy
                    if (child < 0) {
                        const uint32_t code = ~static_cast<uint32_t>(child);
                        pre((code >> 3) * 4, code & 7u);
                    }
                    return Entry{child, tn[i]};
                };
                const Entry first = take(static_cast<uint32_t>(__builtin_ctz(mask)));
                mask &= mask - 1;
                if (mask == 0) {
                    ref = first.ref;
                    continue;
                }
                const Entry second = take(static_cast<uint32_t>(__builtin_ctz(mask)));
                mask &= mask - 1;
                if (mask == 0) {
                    const bool secondNearer = second.t < first.t;
                    stack[sp++] = secondNearer ? first : second;
                    ref = secondNearer ? second.ref : first.ref;
                    continue;
                }
                Entry* const list = stack + sp;
                int count = 0;
                (InsertDescending)(list, count, first);
                (InsertDescending)(list, count, second);
                if constexpr (Lanes::VisitSetBits) {
                    for (; mask != 0; mask &= mask - 1) {
                        (InsertDescending)(list, count, take(static_cast<uint32_t>(__builtin_ctz(mask))));
                    }
                } else {
                    for (uint32_t i = 0; i < Width; ++i) {
                        if (mask & (1u << i)) {
                            (InsertDescending)(list, count, take(i));
                        }
                    }
                }
                assert(sp + count - 1 <= BVH8::StackSize && "deeper than the build allows (MaxDepth)");
                sp += count - 1;
                ref = list[count - 1].ref;
                continue;
            }
        } else {
            const uint32_t code = ~static_cast<uint32_t>(ref);
            const uint32_t leaf = code >> 3;
            uint32_t mask = lanes.TestLeaf(leaves[leaf], tmax, tn);
            if constexpr (Count) {
                ++counters->leaves;
            }
            // tmax may have shrunk since the block was tested.
            auto lane = [&](uint32_t i) -> bool {
                if (tn[i] <= tmax) {
                    if constexpr (Count) {
                        ++counters->primitives;
                    }
                    return fn(leaf * 4 + i, tmax);
                }
                return false;
            };
            if constexpr (Lanes::VisitSetBits) {
                for (uint32_t bits = mask; bits != 0; bits &= bits - 1) {
                    if (lane(static_cast<uint32_t>(__builtin_ctz(bits)))) {
                        return true;
                    }
                }
            } else {
                for (uint32_t i = 0; i < 4; ++i) {
                    if ((mask & (1u << i)) && lane(i)) {
                        return true;
                    }
                }
            }
        }
        // Pop the next entry still within reach.
        for (;;) {
            if (sp == 0) {
                return false;
            }
            const Entry& e = stack[--sp];
            if (e.t <= tmax) {
                ref = e.ref;
                break;
            }
        }
    }
}

// BVH8::Traverse's contract over bvh's own nodes.
template <class Lanes, bool Count, class Fn, class Pre>
bool TraverseBVH8(const BVH8& bvh, const BVHRay& ray, float& tmax, Fn&& fn, Pre&& pre,
                  BVH8::TraversalCounters* counters) {
    return (TraverseNodes<Lanes, Count>)(bvh, bvh.NodeData(), ray, tmax, fn, pre, counters);
}
