// The closest-hit query for several incoherent rays with their walks interleaved
// (ClosestInterleaved, a fallback of ClosestPacket), part of one query path (QueryPathUnit.inl,
// after SingleRayQuery.inl). No include guard.
//
// Each ray keeps its own walk (stack, node, reach) and the rays take turns, one node or leaf each
// (the "interleaved traversal" of Aila and Laine, 2009, on a CPU; Kontkanen, Tabellion and
// Overbeck, 2011): what a ray visits next is prefetched during its turn and has arrived by its
// next. Each ray's steps are exactly those of TraverseBVH8 (delta tree, then main tree), in the
// same order, so its answer is Closest's bit for bit.

void ClosestInterleaved(const WorldBVHDetail::QueryData& d, const Ray* rays, int count, const RaycastSettings& settings,
                        RayCollision* out, uint8_t* hit) {
    constexpr int MaxRays = static_cast<int>(WorldBVH::PacketRays);
    struct Walk {
        using Entry = BVH8::StackEntry;
        const BVH8* tree;  // the delta tree, then the main tree; null when done
        const WorldBVHDetail::SlotShape* slots;
        int32_t ref;
        int sp;
        Entry stack[BVH8::StackSize];
    };
    static_assert(std::is_trivially_destructible_v<Lanes>, "constructed in place, never destroyed");
    alignas(Lanes) unsigned char lanesStorage[sizeof(Lanes) * MaxRays];
    Lanes* lanes = reinterpret_cast<Lanes*>(lanesStorage);
    std::optional<ClosestHitCollector> collectors[MaxRays];
    float tmax[MaxRays];
    Walk walks[MaxRays];
    const RayQueryFilter filter(settings);
    auto visit = [&](int r, const WorldBVHDetail::SlotShape& s) {
        Offer(filter, rays[r], s, settings.hitFromInside, *collectors[r], tmax[r]);
    };
    // The next tree of a walk whose stack ran out (or that starts): delta, then main, then done.
    auto nextTree = [&](Walk& w) {
        const bool fromDelta = w.tree == d.deltaTree;
        w.tree = w.tree == nullptr ? d.deltaTree : fromDelta ? d.mainTree : nullptr;
        w.slots = w.tree == d.deltaTree ? d.deltaShapes : d.mainShapes;
        if (w.tree && w.tree->IsEmpty()) {
            w.tree = w.tree == d.deltaTree ? d.mainTree : nullptr;
            w.slots = d.mainShapes;
            if (w.tree && w.tree->IsEmpty()) {
                w.tree = nullptr;
            }
        }
        w.ref = 0;
        w.sp = 0;
    };
    int live = 0;
    for (int r = 0; r < count; ++r) {
        new (&lanes[r]) Lanes(PrepareWorldRay(rays[r]));
        collectors[r].emplace(settings.maxDistance);
        tmax[r] = collectors[r]->EarlyOutDistance();
        for (GameObject* o : d.always) {
            visit(r, AlwaysSlot(*o));
        }
        walks[r].tree = nullptr;
        nextTree(walks[r]);
        live += walks[r].tree != nullptr;
    }
    alignas(32) float tn[BVH8::NodeWidth];
    while (live > 0) {
        for (int r = 0; r < count; ++r) {
            Walk& w = walks[r];
            if (!w.tree) {
                continue;
            }
            // One step of TraverseBVH8's loop for ray r: a node (descend into its nearest passed
            // child) or a leaf, then, where the loop would pop, the pop.
            bool pop = true;
            if (w.ref >= 0) {
                const BVH8::Node& node = w.tree->NodeData()[static_cast<uint32_t>(w.ref)];
                uint32_t mask = lanes[r].TestNode(node, tmax[r], tn);
                if (mask != 0) {
                    Walk::Entry found[BVH8::NodeWidth];
                    int n = 0;
                    for (; mask != 0; mask &= mask - 1) {
                        const uint32_t i = static_cast<uint32_t>(__builtin_ctz(mask));
                        (InsertDescending)(found, n, Walk::Entry{node.child[i], tn[i]});
                    }
                    for (int i = 0; i < n - 1; ++i) {
                        w.stack[w.sp++] = found[i];
                    }
                    w.ref = found[n - 1].ref;
                    pop = false;
                }
            } else {
                const uint32_t leaf = (~static_cast<uint32_t>(w.ref)) >> 3;
                uint32_t mask = lanes[r].TestLeaf(w.tree->LeafData()[leaf], tmax[r], tn);
                for (; mask != 0; mask &= mask - 1) {
                    const uint32_t i = static_cast<uint32_t>(__builtin_ctz(mask));
                    const WorldBVHDetail::SlotShape& s = w.slots[leaf * 4 + i];
                    if (tn[i] <= tmax[r] && s.shape.kind != PlainShape::None) {
                        visit(r, s);
                    }
                }
            }
            while (pop) {
                if (w.sp == 0) {
                    nextTree(w);
                    live -= w.tree == nullptr;
                    break;
                }
                const Walk::Entry& e = w.stack[--w.sp];
                if (e.t <= tmax[r]) {
                    w.ref = e.ref;
                    break;
                }
            }
            // What the ray's next turn reads starts loading now, and has the other rays' turns
            // to arrive: the node, or the leaf block and its slots.
            if (w.tree) {
                (BVH8PrefetchChild)(*w.tree, w.ref);
#if NCL_BVH_SSE2
                if (w.ref < 0) {
                    const uint32_t code = ~static_cast<uint32_t>(w.ref);
                    for (uint32_t k = 0; k < (code & 7u); ++k) {
                        _mm_prefetch(reinterpret_cast<const char*>(&w.slots[(code >> 3) * 4 + k]), _MM_HINT_T0);
                    }
                }
#endif
            }
        }
    }
    for (int r = 0; r < count; ++r) {
        hit[r] = collectors[r]->HadHit() ? 1 : 0;
        if (hit[r]) {
            out[r] = collectors[r]->Hit();
        }
    }
}
