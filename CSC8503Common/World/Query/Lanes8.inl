// The 8-lane slab test of the AVX2 and AVX-512 query paths, BVHTraverse.inl's Lanes. No include
// guard: included inside each path's target region and namespace. NCL_LANES_MASK_REGISTERS 1 (the
// AVX-512 path) compares into a mask register (AVX-512VL), 0 (AVX2) through MOVMSKPS.
//
// BVHDetail::RayLanes's test on eight lanes at once: the same operations in the same order, so
// the same lanes pass with the same entry distances.
struct Lanes {
    static constexpr bool VisitSetBits = true;  // BVHTraverse.inl
    __m256 on[3], of[3], in[3], inf[3];
    int nr[3], fr[3];
    explicit Lanes(const BVHRay& r) {
        for (int a = 0; a < 3; ++a) {
            on[a] = _mm256_set1_ps(r.orgNear[a]);
            of[a] = _mm256_set1_ps(r.orgFar[a]);
            in[a] = _mm256_set1_ps(r.invNear[a]);
            inf[a] = _mm256_set1_ps(r.invFar[a]);
            nr[a] = r.nearRow[a];
            fr[a] = r.farRow[a];
        }
    }
    uint32_t TestNode(const BVH8::Node& n, float tmax, float* tNear) const {
        const float* b = &n.bounds[0][0];
        constexpr int S = BVH8::NodeWidth;
        const __m256 n0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + nr[0] * S), on[0]), in[0]);
        const __m256 n1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + nr[1] * S), on[1]), in[1]);
        const __m256 n2 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + nr[2] * S), on[2]), in[2]);
        const __m256 f0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + fr[0] * S), of[0]), inf[0]);
        const __m256 f1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + fr[1] * S), of[1]), inf[1]);
        const __m256 f2 = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(b + fr[2] * S), of[2]), inf[2]);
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
    uint32_t TestLeaf(const BVH8::Leaf& l, float tmax, float* tNear) const {
        const float* b = &l.bounds[0][0];
        const __m128 n0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + nr[0] * 4), _mm256_castps256_ps128(on[0])), _mm256_castps256_ps128(in[0]));
        const __m128 n1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + nr[1] * 4), _mm256_castps256_ps128(on[1])), _mm256_castps256_ps128(in[1]));
        const __m128 n2 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + nr[2] * 4), _mm256_castps256_ps128(on[2])), _mm256_castps256_ps128(in[2]));
        const __m128 f0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + fr[0] * 4), _mm256_castps256_ps128(of[0])), _mm256_castps256_ps128(inf[0]));
        const __m128 f1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + fr[1] * 4), _mm256_castps256_ps128(of[1])), _mm256_castps256_ps128(inf[1]));
        const __m128 f2 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(b + fr[2] * 4), _mm256_castps256_ps128(of[2])), _mm256_castps256_ps128(inf[2]));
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
