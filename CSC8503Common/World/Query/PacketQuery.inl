// The closest-hit query for a packet of rays (WorldBVH::ClosestPacket), part of one query path
// (QueryPathUnit.inl, after SingleRayQuery.inl and InterleavedQuery.inl). No include guard.
//
// One traversal for the whole packet (Wald et al., "Interactive Rendering with Coherent Ray
// Tracing", 2001), a child entered when its box passes the interval test of the packet's slabs
// (Wald, Boulos and Shirley, "Ray Tracing Deformable Scenes Using Dynamic Bounding Volume
// Hierarchies", 2007); at a leaf each ray runs its own leaf and shape tests. The interval test is
// conservative bit for bit: with every ray's near (far) plane on the same side, ray i's computed
// entry fl(fl(b - o_i) * inv_i) lies between the products of the corners of
// [fl(b - max o), fl(b - min o)] x [min inv, max inv] (rounding is monotonic), so a box any ray
// would enter the packet enters. Each ray tests every slot its own traversal would (and maybe
// more), and keeps the minimum by (distance, world ID): RaycastClosest's answer bit for bit.

constexpr int PacketMaxRays = static_cast<int>(WorldBVH::PacketRays);

// The packet's interval slab constants, four lanes wide.
struct PacketLanes {
    // Per axis, the smallest (Lo) and largest (Hi) of the rays' BVHRay values.
    BVHDetail::F4 orgNearLo[3], orgNearHi[3], orgFarLo[3], orgFarHi[3];
    BVHDetail::F4 invNearLo[3], invNearHi[3], invFarLo[3], invFarHi[3];
    int nearRow[3], farRow[3];

    PacketLanes(const BVHRay* rays, int count) {
        float range[3][8];
        for (int a = 0; a < 3; ++a) {
            float* v = range[a];
            const float first[4] = {rays[0].orgNear[a], rays[0].orgFar[a], rays[0].invNear[a], rays[0].invFar[a]};
            for (int k = 0; k < 4; ++k) {
                v[2 * k] = v[2 * k + 1] = first[k];
            }
            for (int i = 1; i < count; ++i) {
                const float x[4] = {rays[i].orgNear[a], rays[i].orgFar[a], rays[i].invNear[a], rays[i].invFar[a]};
                for (int k = 0; k < 4; ++k) {
                    v[2 * k] = std::min(v[2 * k], x[k]);
                    v[2 * k + 1] = std::max(v[2 * k + 1], x[k]);
                }
            }
        }
        Set(range, rays[0].nearRow, rays[0].farRow);
    }
    // From the ranges directly: per axis {orgNear, orgFar, invNear, invFar} as (lo, hi) pairs, and
    // the rows every ray shares.
    PacketLanes(const float (&range)[3][8], const int (&near)[3], const int (&far)[3]) { Set(range, near, far); }

    void Set(const float (&range)[3][8], const int (&near)[3], const int (&far)[3]) {
        using namespace BVHDetail;
        for (int a = 0; a < 3; ++a) {
            const float* v = range[a];
            orgNearLo[a] = Splat(v[0]), orgNearHi[a] = Splat(v[1]);
            orgFarLo[a] = Splat(v[2]), orgFarHi[a] = Splat(v[3]);
            invNearLo[a] = Splat(v[4]), invNearHi[a] = Splat(v[5]);
            invFarLo[a] = Splat(v[6]), invFarHi[a] = Splat(v[7]);
            nearRow[a] = near[a];
            farRow[a] = far[a];
        }
    }

    // Bit i set when box i of the four at `b` (rows `stride` floats apart) may be entered by some
    // ray of the packet within [0, tmax]; the packet's entry distance in tNear[i].
    int Test(const float* b, size_t stride, float tmax, float* tNear) const {
        using namespace BVHDetail;
        F4 tn = Splat(0.0f), tf = Splat(tmax);
        for (int a = 0; a < 3; ++a) {
            const F4 bn = Load(b + nearRow[a] * stride), bf = Load(b + farRow[a] * stride);
            const F4 nLo = Sub(bn, orgNearHi[a]), nHi = Sub(bn, orgNearLo[a]);
            const F4 fLo = Sub(bf, orgFarHi[a]), fHi = Sub(bf, orgFarLo[a]);
            const F4 near = Min(Min(Mul(nLo, invNearLo[a]), Mul(nLo, invNearHi[a])),
                                Min(Mul(nHi, invNearLo[a]), Mul(nHi, invNearHi[a])));
            const F4 far = Max(Max(Mul(fLo, invFarLo[a]), Mul(fLo, invFarHi[a])),
                               Max(Mul(fHi, invFarLo[a]), Mul(fHi, invFarHi[a])));
            tn = Max(near, tn);
            tf = Min(far, tf);
        }
        Store(tNear, tn);
        return LessEqualMask(tn, tf);
    }
    uint32_t TestNode(const BVH8::Node& n, float tmax, float* tNear) const {
        uint32_t mask = 0;
        for (uint32_t h = 0; h < BVH8::NodeWidth; h += 4) {
            mask |= static_cast<uint32_t>(Test(&n.bounds[0][h], BVH8::NodeWidth, tmax, tNear + h)) << h;
        }
        return mask;
    }
};

// Walks the tree once for the packet: fn(ray, slot, rayTmax) for every slot ray `ray` would visit
// on its own (and perhaps others); tmax[i] is ray i's reach, shrunk by fn.
template <class Fn>
void TraversePacket(const BVH8& bvh, const BVHRay* rays, const Lanes* lanes, int count, float* tmax, Fn&& fn) {
    if (bvh.IsEmpty()) {
        return;
    }
    constexpr uint32_t Width = BVH8::NodeWidth;
    using Entry = BVH8::StackEntry;
    Entry stack[BVH8::StackSize];
    int sp = 0;
    const PacketLanes packet(rays, count);
    float reach = 0.0f;  // the farthest any ray still looks
    for (int i = 0; i < count; ++i) {
        reach = std::max(reach, tmax[i]);
    }
    const BVH8::Node* const nodes = bvh.NodeData();
    const BVH8::Leaf* const leaves = bvh.LeafData();
    alignas(32) float tn[Width];
    int32_t ref = 0;
    for (;;) {
        if (ref >= 0) {
            const BVH8::Node& node = nodes[static_cast<uint32_t>(ref)];
            uint32_t mask = packet.TestNode(node, reach, tn);
            if (mask != 0) {
                Entry hit[Width];
                int n = 0;
                for (; mask != 0; mask &= mask - 1) {
                    const uint32_t i = static_cast<uint32_t>(__builtin_ctz(mask));
                    (BVH8PrefetchChild)(bvh, node.child[i]);
                    (InsertDescending)(hit, n, Entry{node.child[i], tn[i]});
                }
                for (int i = 0; i < n - 1; ++i) {
                    stack[sp++] = hit[i];
                }
                ref = hit[n - 1].ref;
                continue;
            }
        } else {
            const uint32_t leaf = (~static_cast<uint32_t>(ref)) >> 3;
            alignas(32) float ln[4];
            // The packet's test of the block's boxes first: when no ray can enter any, no ray's
            // own test needs to run (and the reach stays).
            if (packet.Test(&leaves[leaf].bounds[0][0], 4, reach, ln) != 0) {
                reach = 0.0f;
                for (int r = 0; r < count; ++r) {
                    uint32_t mask = lanes[r].TestLeaf(leaves[leaf], tmax[r], ln);
                    for (; mask != 0; mask &= mask - 1) {
                        const uint32_t i = static_cast<uint32_t>(__builtin_ctz(mask));
                        if (ln[i] <= tmax[r]) {
                            fn(r, leaf * 4 + i, tmax[r]);
                        }
                    }
                    reach = std::max(reach, tmax[r]);
                }
            }
        }
        for (;;) {
            if (sp == 0) {
                return;
            }
            const Entry& e = stack[--sp];
            if (e.t <= reach) {
                ref = e.ref;
                break;
            }
        }
    }
}

// RaycastClosest for each of rays[0..count) (count <= PacketMaxRays, every ray valid), as one
// packet when the rays allow it: every direction component with the same sign across the packet
// (so the near planes agree) and the directions within 0.05 rad of the first (beyond that the
// intervals pass too many boxes to pay); otherwise one ray at a time, or, when `interleave`, one
// walk per ray, interleaved (InterleavedQuery.inl).
void ClosestPacket(const WorldBVHDetail::QueryData& d, const Ray* rays, int count, const RaycastSettings& settings,
                   bool interleave, RayCollision* out, uint8_t* hit) {
    BVHRay br[PacketMaxRays];
    bool packet = count > 1;
    for (int i = 0; i < count && packet; ++i) {
        br[i] = PrepareWorldRay(rays[i]);
        const auto& d0 = rays[0].GetDirection();
        const auto& di = rays[i].GetDirection();
        packet = d0.x * di.x + d0.y * di.y + d0.z * di.z >= 0.99875f;  // cos 0.05
        for (int a = 0; a < 3 && packet; ++a) {
            packet = br[i].nearRow[a] == br[0].nearRow[a];
        }
    }
    if (!packet) {
        if (interleave) {
            ClosestInterleaved(d, rays, count, settings, out, hit);
        } else {
            for (int i = 0; i < count; ++i) {
                hit[i] = Closest(d, rays[i], settings, out[i]) ? 1 : 0;
            }
        }
        return;
    }
    const RayQueryFilter filter(settings);
    static_assert(std::is_trivially_destructible_v<Lanes>, "constructed in place, never destroyed");
    alignas(Lanes) unsigned char lanesStorage[sizeof(Lanes) * PacketMaxRays];
    Lanes* lanes = reinterpret_cast<Lanes*>(lanesStorage);
    std::optional<ClosestHitCollector> collectors[PacketMaxRays];
    float tmax[PacketMaxRays];
    for (int i = 0; i < count; ++i) {
        new (&lanes[i]) Lanes(br[i]);
        collectors[i].emplace(settings.maxDistance);
        tmax[i] = collectors[i]->EarlyOutDistance();
    }
    auto visit = [&](int r, const WorldBVHDetail::SlotShape& s, float& t) {
        Offer(filter, rays[r], s, settings.hitFromInside, *collectors[r], t);
    };
    for (GameObject* o : d.always) {
        const WorldBVHDetail::SlotShape s = AlwaysSlot(*o);
        for (int r = 0; r < count; ++r) {
            visit(r, s, tmax[r]);
        }
    }
    auto onSlot = [&](const WorldBVHDetail::SlotShape* slots) {
        return [&visit, slots](int r, uint32_t slot, float& t) {
            const WorldBVHDetail::SlotShape& s = slots[slot];
            if (s.shape.kind != PlainShape::None) {
                visit(r, s, t);
            }
        };
    };
    (TraversePacket)(*d.deltaTree, br, lanes, count, tmax, onSlot(d.deltaShapes));
    (TraversePacket)(*d.mainTree, br, lanes, count, tmax, onSlot(d.mainShapes));
    for (int i = 0; i < count; ++i) {
        hit[i] = collectors[i]->HadHit() ? 1 : 0;
        if (hit[i]) {
            out[i] = collectors[i]->Hit();
        }
    }
}
