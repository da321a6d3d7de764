// The 8-lane slab test of the AVX2 and AVX-512 query paths, BVHTraverse.inl's Lanes, part of one
// query path (QueryPathUnit.inl). No include guard. NCL_LANES_MASK_REGISTERS 1 compares into a mask
// register (AVX-512VL), 0 through MOVMSKPS. The same operations in the same order as
// BVHDetail::RayLanes, so the same lanes pass with the same entry distances.
struct Lanes {
    static constexpr bool VisitSetBits = true;  // BVHTraverse.inl
    static constexpr bool QuantisedNodes = true;
    __m256 orgNear[3], orgFar[3], invNear[3], invFar[3];
    int nearRow[3], farRow[3];
    explicit Lanes(const BVHRay& r) {
        for (int a = 0; a < 3; ++a) {
            orgNear[a] = _mm256_set1_ps(r.orgNear[a]);
            orgFar[a] = _mm256_set1_ps(r.orgFar[a]);
            invNear[a] = _mm256_set1_ps(r.invNear[a]);
            invFar[a] = _mm256_set1_ps(r.invFar[a]);
            nearRow[a] = r.nearRow[a];
            farRow[a] = r.farRow[a];
        }
    }
    uint32_t TestNode(const BVH8::Node& n, float tmax, float* tNear) const {
        const float* b = &n.bounds[0][0];
        constexpr int S = BVH8::NodeWidth;
        const __m256 n0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + nearRow[0] * S), orgNear[0]), invNear[0]);
        const __m256 n1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + nearRow[1] * S), orgNear[1]), invNear[1]);
        const __m256 n2 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + nearRow[2] * S), orgNear[2]), invNear[2]);
        const __m256 f0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + farRow[0] * S), orgFar[0]), invFar[0]);
        const __m256 f1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + farRow[1] * S), orgFar[1]), invFar[1]);
        const __m256 f2 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + farRow[2] * S), orgFar[2]), invFar[2]);
        // MINPS/MAXPS order as RayLanes: a NaN in the first operand gives the second.
        const __m256 tn = _mm256_max_ps(n0, _mm256_max_ps(n1, _mm256_max_ps(n2, _mm256_setzero_ps())));
        const __m256 tf = _mm256_min_ps(f0, _mm256_min_ps(f1, _mm256_min_ps(f2, _mm256_set1_ps(tmax))));
        _mm256_store_ps(tNear, tn);
#if NCL_LANES_MASK_REGISTERS
        return static_cast<uint32_t>(_mm256_cmp_ps_mask(tn, tf, _CMP_LE_OS));
#else
        return static_cast<uint32_t>(_mm256_movemask_ps(_mm256_cmp_ps(tn, tf, _CMP_LE_OS)));
#endif
    }
    // The same test on the decoded planes of a quantised node (BVH8QuantisedNode), empty lanes
    // masked off.
    uint32_t TestNode(const BVH8QuantisedNode& n, float tmax, float* tNear) const {
        auto plane = [&n](int row, int axis) {
            const __m128i q = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(n.q[row]));
            const __m256 qf = _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(q));
            return _mm256_add_ps(_mm256_mul_ps(qf, _mm256_set1_ps(n.scale[axis])), _mm256_set1_ps(n.origin[axis]));
        };
        const __m256 n0 = _mm256_mul_ps(_mm256_sub_ps(plane(nearRow[0], 0), orgNear[0]), invNear[0]);
        const __m256 n1 = _mm256_mul_ps(_mm256_sub_ps(plane(nearRow[1], 1), orgNear[1]), invNear[1]);
        const __m256 n2 = _mm256_mul_ps(_mm256_sub_ps(plane(nearRow[2], 2), orgNear[2]), invNear[2]);
        const __m256 f0 = _mm256_mul_ps(_mm256_sub_ps(plane(farRow[0], 0), orgFar[0]), invFar[0]);
        const __m256 f1 = _mm256_mul_ps(_mm256_sub_ps(plane(farRow[1], 1), orgFar[1]), invFar[1]);
        const __m256 f2 = _mm256_mul_ps(_mm256_sub_ps(plane(farRow[2], 2), orgFar[2]), invFar[2]);
        const __m256 tn = _mm256_max_ps(n0, _mm256_max_ps(n1, _mm256_max_ps(n2, _mm256_setzero_ps())));
        const __m256 tf = _mm256_min_ps(f0, _mm256_min_ps(f1, _mm256_min_ps(f2, _mm256_set1_ps(tmax))));
        _mm256_store_ps(tNear, tn);
#if NCL_LANES_MASK_REGISTERS
        return static_cast<uint32_t>(_mm256_cmp_ps_mask(tn, tf, _CMP_LE_OS)) & n.lanes;
#else
        return static_cast<uint32_t>(_mm256_movemask_ps(_mm256_cmp_ps(tn, tf, _CMP_LE_OS))) & n.lanes;
#endif
    }
    // The lower four lanes.
    static __m128 Low(__m256 v) { return _mm256_castps256_ps128(v); }
    uint32_t TestLeaf(const BVH8::Leaf& l, float tmax, float* tNear) const {
        const float* b = &l.bounds[0][0];
        const __m128 n0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + nearRow[0] * 4), Low(orgNear[0])), Low(invNear[0]));
        const __m128 n1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + nearRow[1] * 4), Low(orgNear[1])), Low(invNear[1]));
        const __m128 n2 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + nearRow[2] * 4), Low(orgNear[2])), Low(invNear[2]));
        const __m128 f0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + farRow[0] * 4), Low(orgFar[0])), Low(invFar[0]));
        const __m128 f1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + farRow[1] * 4), Low(orgFar[1])), Low(invFar[1]));
        const __m128 f2 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + farRow[2] * 4), Low(orgFar[2])), Low(invFar[2]));
        const __m128 tn = _mm_max_ps(n0, _mm_max_ps(n1, _mm_max_ps(n2, _mm_setzero_ps())));
        const __m128 tf = _mm_min_ps(f0, _mm_min_ps(f1, _mm_min_ps(f2, _mm_set1_ps(tmax))));
        _mm_store_ps(tNear, tn);
#if NCL_LANES_MASK_REGISTERS
        return static_cast<uint32_t>(_mm_cmp_ps_mask(tn, tf, _CMP_LE_OS));
#else
        return static_cast<uint32_t>(_mm_movemask_ps(_mm_cmp_ps(tn, tf, _CMP_LE_OS)));
#endif
    }
};
