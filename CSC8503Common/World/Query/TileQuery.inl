// The closest-hit query for a screen tile of up to 64 camera rays (WorldBVH::ClosestTile), part of
// one query path (QueryPathUnit.inl, after PacketQuery.inl). No include guard.
//
// A large packet walked once (Reshetov, Soupikov and Hurley, "Multi-Level Ray Tracing
// Algorithm", 2005; Wald, Boulos and Shirley, 2007): a node's children pass PacketLanes' interval
// test, which is conservative bit for bit (PacketQuery.inl), and no ray is tested on its own above
// the leaves. At a leaf block the packet's test of the four boxes picks those any ray may enter;
// each of those is tested against every ray of the tile at once, TileVec::Width rays a step, by
// the very operations of the ray's own walk (Lanes::TestLeaf, BVH.h's RayLanes), so a ray runs
// the shape test of every slot its own walk would (and perhaps more) and keeps the minimum by
// (distance, world ID): RaycastClosest's answer bit for bit.

constexpr int TileMaxRays = static_cast<int>(WorldBVH::TileRays);

// Single-precision vectors across rays: eight on the 8-lane paths, four on the baseline, with the
// operand order of the slab tests (MINPS/MAXPS give the second operand for a NaN).
struct TileVec {
#if NCL_QUERY_PATH_LANES == 8
    static constexpr int Width = 8;
    __m256 v;
    static TileVec Load(const float* p) { return {_mm256_load_ps(p)}; }
    static TileVec Splat(float x) { return {_mm256_set1_ps(x)}; }
    static TileVec Sub(TileVec a, TileVec b) { return {_mm256_sub_ps(a.v, b.v)}; }
    static TileVec Mul(TileVec a, TileVec b) { return {_mm256_mul_ps(a.v, b.v)}; }
    static TileVec Min(TileVec a, TileVec b) { return {_mm256_min_ps(a.v, b.v)}; }
    static TileVec Max(TileVec a, TileVec b) { return {_mm256_max_ps(a.v, b.v)}; }
    static uint32_t LessEqual(TileVec a, TileVec b) {
        return static_cast<uint32_t>(_mm256_movemask_ps(_mm256_cmp_ps(a.v, b.v, _CMP_LE_OS)));
    }
    void Store(float* p) const { _mm256_store_ps(p, v); }
#else
    static constexpr int Width = 4;
    BVHDetail::F4 v;
    static TileVec Load(const float* p) { return {BVHDetail::Load(p)}; }
    static TileVec Splat(float x) { return {BVHDetail::Splat(x)}; }
    static TileVec Sub(TileVec a, TileVec b) { return {BVHDetail::Sub(a.v, b.v)}; }
    static TileVec Mul(TileVec a, TileVec b) { return {BVHDetail::Mul(a.v, b.v)}; }
    static TileVec Min(TileVec a, TileVec b) { return {BVHDetail::Min(a.v, b.v)}; }
    static TileVec Max(TileVec a, TileVec b) { return {BVHDetail::Max(a.v, b.v)}; }
    static uint32_t LessEqual(TileVec a, TileVec b) { return static_cast<uint32_t>(BVHDetail::LessEqualMask(a.v, b.v)); }
    void Store(float* p) const { BVHDetail::Store(p, v); }
#endif
};
static_assert(TileMaxRays % TileVec::Width == 0, "whole vectors of rays");

// The tile's rays as structure-of-arrays BVHRay values, padded to whole vectors with rays that
// pass no box (reach -1, below every entry distance, which is at least 0).
struct alignas(32) TileRayData {
    float orgNear[3][TileMaxRays], orgFar[3][TileMaxRays], invNear[3][TileMaxRays], invFar[3][TileMaxRays];
    float tmax[TileMaxRays];
    int nearRow[3], farRow[3];  // the same for every ray of a tile
    int vectors = 0;            // ceil(count / Width)

    // Stores ray i's values (rows as BVHRay's; every ray of the tile has ray 0's).
    void Set(int i, const BVHRay& r) {
        for (int a = 0; a < 3; ++a) {
            orgNear[a][i] = r.orgNear[a];
            orgFar[a][i] = r.orgFar[a];
            invNear[a][i] = r.invNear[a];
            invFar[a][i] = r.invFar[a];
        }
    }
    // After Set(0..count): the padding and the rows.
    void Finish(const BVHRay& first, int count) {
        vectors = (count + TileVec::Width - 1) / TileVec::Width;
        for (int a = 0; a < 3; ++a) {
            nearRow[a] = first.nearRow[a];
            farRow[a] = first.farRow[a];
            for (int i = count; i < vectors * TileVec::Width; ++i) {
                orgNear[a][i] = orgFar[a][i] = 0.0f;
                invNear[a][i] = invFar[a][i] = 1.0f;
            }
        }
        for (int i = count; i < vectors * TileVec::Width; ++i) {
            tmax[i] = -1.0f;
        }
    }

    // The smallest and largest of row[0..count) (count >= 1), for PacketLanes.
    static void Range(const float* row, int count, float& lo, float& hi) {
        const int whole = count / TileVec::Width * TileVec::Width;
        lo = hi = row[0];
        if (whole > 0) {
            TileVec mn = TileVec::Load(row), mx = mn;
            for (int i = TileVec::Width; i < whole; i += TileVec::Width) {
                mn = TileVec::Min(TileVec::Load(row + i), mn);
                mx = TileVec::Max(TileVec::Load(row + i), mx);
            }
            alignas(32) float l[TileVec::Width], h[TileVec::Width];
            mn.Store(l);
            mx.Store(h);
            for (int i = 0; i < TileVec::Width; ++i) {
                lo = std::min(lo, l[i]);
                hi = std::max(hi, h[i]);
            }
        }
        for (int i = whole; i < count; ++i) {
            lo = std::min(lo, row[i]);
            hi = std::max(hi, row[i]);
        }
    }
    // The packet's interval constants over rays [0, count).
    PacketLanes Packet(int count) const {
        float range[3][8];
        for (int a = 0; a < 3; ++a) {
            Range(orgNear[a], count, range[a][0], range[a][1]);
            Range(orgFar[a], count, range[a][2], range[a][3]);
            Range(invNear[a], count, range[a][4], range[a][5]);
            Range(invFar[a], count, range[a][6], range[a][7]);
        }
        return PacketLanes(range, nearRow, farRow);
    }

    // The farthest any ray still looks.
    float Reach() const {
        TileVec m = TileVec::Load(tmax);
        for (int g = 1; g < vectors; ++g) {
            m = TileVec::Max(TileVec::Load(tmax + g * TileVec::Width), m);
        }
        alignas(32) float lanes[TileVec::Width];
        m.Store(lanes);
        float r = lanes[0];
        for (int i = 1; i < TileVec::Width; ++i) {
            r = std::max(r, lanes[i]);
        }
        return r;
    }

    // Bit i of word g: ray g * Width + i passes box `box` of the leaf block within its own reach,
    // as that ray's own leaf test computes it.
    uint32_t TestBox(const BVH8::Leaf& leaf, uint32_t box, int g) const {
        const int o = g * TileVec::Width;
        auto near = [&](int a) {
            return TileVec::Mul(TileVec::Sub(TileVec::Splat(leaf.bounds[nearRow[a]][box]), TileVec::Load(orgNear[a] + o)),
                                TileVec::Load(invNear[a] + o));
        };
        auto far = [&](int a) {
            return TileVec::Mul(TileVec::Sub(TileVec::Splat(leaf.bounds[farRow[a]][box]), TileVec::Load(orgFar[a] + o)),
                                TileVec::Load(invFar[a] + o));
        };
        using V = TileVec;
        const V tn = V::Max(near(0), V::Max(near(1), V::Max(near(2), V::Splat(0.0f))));
        const V tf = V::Min(far(0), V::Min(far(1), V::Min(far(2), V::Load(tmax + o))));
        return V::LessEqual(tn, tf);
    }
};

// Walks the tree once for the tile: fn(ray, slot, rays.tmax[ray]) for every slot ray `ray` would
// visit on its own (and perhaps others). With Count, adds to *counters the nodes and leaf blocks
// the tile tested and the (ray, box) pairs that passed.
template <bool Count, class Fn>
void TraverseTile(const BVH8& bvh, const PacketLanes& packet, TileRayData& rays, Fn&& fn,
                  BVH8::TraversalCounters* counters) {
    if (bvh.IsEmpty()) {
        return;
    }
    constexpr uint32_t Width = BVH8::NodeWidth;
    using Entry = BVH8::StackEntry;
    Entry stack[BVH8::StackSize];
    int sp = 0;
    float reach = rays.Reach();
    const BVH8::Node* const nodes = bvh.NodeData();
    const BVH8::Leaf* const leaves = bvh.LeafData();
    alignas(32) float tn[Width];
    int32_t ref = 0;
    for (;;) {
        if (ref >= 0) {
            const BVH8::Node& node = nodes[static_cast<uint32_t>(ref)];
            if constexpr (Count) {
                ++counters->nodes;
            }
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
            // The boxes some ray may enter; each against every ray.
            uint32_t boxes = static_cast<uint32_t>(packet.Test(&leaves[leaf].bounds[0][0], 4, reach, ln));
            if constexpr (Count) {
                ++counters->leaves;
            }
            bool visited = false;
            for (; boxes != 0; boxes &= boxes - 1) {
                const uint32_t box = static_cast<uint32_t>(__builtin_ctz(boxes));
                for (int g = 0; g < rays.vectors; ++g) {
                    for (uint32_t m = rays.TestBox(leaves[leaf], box, g); m != 0; m &= m - 1) {
                        const int r = g * TileVec::Width + __builtin_ctz(m);
                        if constexpr (Count) {
                            ++counters->primitives;
                        }
                        fn(r, leaf * 4 + box, rays.tmax[r]);
                        visited = true;
                    }
                }
            }
            if (visited) {
                reach = rays.Reach();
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

// Fills data's rays [0, count) with PrepareWorldRay's values for rays[0..count) (`first` is ray
// 0's); false, with data partly filled, as soon as some ray's direction signs differ from ray
// 0's or its direction lies more than 0.05 rad from ray 0's. The 8-lane paths prepare eight rays
// at a time with BVHRay::Make's and PrepareWorldRay's operations (IEEE division, the same
// selections, no fused products), so the values are the same bit for bit.
bool PrepareTile(const Ray* rays, int count, const BVHRay& first, TileRayData& data) {
    const auto& d0 = rays[0].GetDirection();
    constexpr float MinCos = 0.99875f;  // cos 0.05
#if NCL_QUERY_PATH_LANES == 8
    constexpr int W = TileVec::Width;
    const int firstSigns = (first.nearRow[0] == 3 ? 1 : 0) | (first.nearRow[1] == 4 ? 2 : 0) | (first.nearRow[2] == 5 ? 4 : 0);
    const __m256 signBit = _mm256_set1_ps(-0.0f);
    for (int base = 0; base < count; base += W) {
        // The eight rays' values by lane (the tail repeats ray 0), put together in registers: eight
        // scalar stores read back as one vector would stall on store forwarding.
        const Ray* r[W];
        for (int k = 0; k < W; ++k) {
            r[k] = &rays[base + k < count ? base + k : 0];
        }
        auto lanes = [&r](auto field) {
            return _mm256_setr_ps(field(*r[0]), field(*r[1]), field(*r[2]), field(*r[3]), field(*r[4]), field(*r[5]),
                                  field(*r[6]), field(*r[7]));
        };
        const __m256 pv[3] = {lanes([](const Ray& x) { return x.GetPosition().x; }),
                              lanes([](const Ray& x) { return x.GetPosition().y; }),
                              lanes([](const Ray& x) { return x.GetPosition().z; })};
        const __m256 dv[3] = {lanes([](const Ray& x) { return x.GetDirection().x; }),
                              lanes([](const Ray& x) { return x.GetDirection().y; }),
                              lanes([](const Ray& x) { return x.GetDirection().z; })};
        const __m256 cosine = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(d0.x), dv[0]),
                                                          _mm256_mul_ps(_mm256_set1_ps(d0.y), dv[1])),
                                            _mm256_mul_ps(_mm256_set1_ps(d0.z), dv[2]));
        if (_mm256_movemask_ps(_mm256_cmp_ps(cosine, _mm256_set1_ps(MinCos), _CMP_GE_OQ)) != 0xFF) {
            return false;
        }
        // PrepareWorldRay: the margin from the origin's largest magnitude.
        const __m256 largest = _mm256_max_ps(_mm256_max_ps(_mm256_andnot_ps(signBit, pv[0]), _mm256_andnot_ps(signBit, pv[1])),
                                             _mm256_andnot_ps(signBit, pv[2]));
        const __m256 margin = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(WorldBoundsGrowth), largest),
                                            _mm256_set1_ps(WorldBoundsFloor));
        for (int a = 0; a < 3; ++a) {
            // BVHRay::Make, per axis.
            const __m256 negative = _mm256_castsi256_ps(_mm256_srai_epi32(_mm256_castps_si256(dv[a]), 31));
            const int signs = _mm256_movemask_ps(negative);
            if (signs != ((firstSigns >> a) & 1 ? 0xFF : 0)) {
                return false;
            }
            const __m256 huge = _mm256_blendv_ps(_mm256_set1_ps(BVHRay::HugeInverse), _mm256_set1_ps(-BVHRay::HugeInverse), negative);
            const __m256 large = _mm256_cmp_ps(_mm256_andnot_ps(signBit, dv[a]), _mm256_set1_ps(BVHRay::TinyDirection), _CMP_GT_OQ);
            const __m256 inv = _mm256_blendv_ps(huge, _mm256_div_ps(_mm256_set1_ps(1.0f), dv[a]), large);
            const __m256 toNear = _mm256_blendv_ps(_mm256_xor_ps(margin, signBit), margin, negative);
            _mm256_store_ps(data.orgNear[a] + base, _mm256_sub_ps(pv[a], toNear));
            _mm256_store_ps(data.orgFar[a] + base, _mm256_add_ps(pv[a], toNear));
            _mm256_store_ps(data.invNear[a] + base, inv);
            _mm256_store_ps(data.invFar[a] + base, _mm256_mul_ps(inv, _mm256_set1_ps(BVHRay::FarScale)));
        }
    }
    return true;
#else
    data.Set(0, first);
    for (int i = 1; i < count; ++i) {
        const auto& di = rays[i].GetDirection();
        if (!(d0.x * di.x + d0.y * di.y + d0.z * di.z >= MinCos)) {
            return false;
        }
        const BVHRay r = PrepareWorldRay(rays[i]);
        for (int a = 0; a < 3; ++a) {
            if (r.nearRow[a] != first.nearRow[a]) {
                return false;
            }
        }
        data.Set(i, r);
    }
    return true;
#endif
}

// The nearest hit of one ray of a tile, as ClosestHitCollector keeps it (equal distances go to
// the lower world ID), kept in the caller's arrays: the hit in `best` (written only on a hit),
// whether there is one in `found`, the reach in `limit`.
struct TileRayCollector {
    RayCollision& best;
    uint8_t& found;
    int& bestID;
    float& limit;
    float EarlyOutDistance() const { return limit; }
    void AddHit(const RayCollision& c, int worldID) {
        if (!found || c.rayDistance < best.rayDistance || (c.rayDistance == best.rayDistance && worldID < bestID)) {
            best = c;
            bestID = worldID;
            found = 1;
            limit = c.rayDistance;
        }
    }
};

// RaycastClosest for each of rays[0..count) (count <= TileMaxRays, every ray valid), as one
// packet when the rays allow it: more than PacketMaxRays of them, every direction component with
// the same sign across the tile and the directions within 0.05 rad of the first; otherwise as
// runs of PacketMaxRays through ClosestPacket (`interleave` as its). True when walked as one packet.
// With Count, adds what it did to *counters.
template <bool Count>
bool ClosestTileImpl(const WorldBVHDetail::QueryData& d, const Ray* rays, int count, const RaycastSettings& settings,
                     bool interleave, RayCollision* out, uint8_t* hit, WorldBVHDetail::QueryCounters* counters) {
    TileRayData data;
    const BVHRay first = PrepareWorldRay(rays[0]);
    const bool tile = count > PacketMaxRays && (PrepareTile)(rays, count, first, data);
    if (!tile && Count) {
        for (int i = 0; i < count; ++i) {
            hit[i] = ClosestCounted(d, rays[i], settings, out[i], *counters) ? 1 : 0;
        }
        return false;
    }
    if (!tile) {
        for (int i = 0; i < count; i += PacketMaxRays) {
            ClosestPacket(d, rays + i, std::min(PacketMaxRays, count - i), settings, interleave, out + i, hit + i);
        }
        return false;
    }
    data.Finish(first, count);
    const PacketLanes packet = data.Packet(count);
    const RayQueryFilter filter(settings);
    int bestID[TileMaxRays];
    for (int i = 0; i < count; ++i) {
        hit[i] = 0;
        data.tmax[i] = settings.maxDistance;
    }
    auto visit = [&](int r, const WorldBVHDetail::SlotShape& s, float& t) {
        TileRayCollector collector{out[r], hit[r], bestID[r], t};
        if constexpr (Count) {
            counters->shapeTests += filter.Passes(s.filterBits, s.object) ? 1u : 0u;
        }
        Offer(filter, rays[r], s, settings.hitFromInside, collector, t);
    };
    for (GameObject* o : d.always) {
        const WorldBVHDetail::SlotShape s = AlwaysSlot(*o);
        for (int r = 0; r < count; ++r) {
            visit(r, s, data.tmax[r]);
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
    BVH8::TraversalCounters* walk = Count ? &counters->walk : nullptr;
    (TraverseTile<Count>)(*d.deltaTree, packet, data, onSlot(d.deltaShapes), walk);
    (TraverseTile<Count>)(*d.mainTree, packet, data, onSlot(d.mainShapes), walk);
    return true;
}

bool ClosestTile(const WorldBVHDetail::QueryData& d, const Ray* rays, int count, const RaycastSettings& settings,
                 bool interleave, RayCollision* out, uint8_t* hit) {
    return ClosestTileImpl<false>(d, rays, count, settings, interleave, out, hit, nullptr);
}

// ClosestTile, adding to `counters` what the tile's walk did (nodes and leaf blocks once per tile,
// (ray, box) passes and shape tests per ray); a run that is not a tile is walked and counted one
// ray at a time (ClosestCounted).
bool ClosestTileCounted(const WorldBVHDetail::QueryData& d, const Ray* rays, int count, const RaycastSettings& settings,
                        RayCollision* out, uint8_t* hit, WorldBVHDetail::QueryCounters& counters) {
    return ClosestTileImpl<true>(d, rays, count, settings, false, out, hit, &counters);
}
