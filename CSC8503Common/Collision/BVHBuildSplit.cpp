// BVH8's node split (BVHBuild.h): top-down binned SAH (Wald 2007) on the primitives' centroids.
#include "BVHBuild.h"

#include <algorithm>
#include <thread>
#include <vector>

using namespace NCL::CSC8503;
using namespace NCL::CSC8503::BVHBuildDetail;

namespace {
    Bounds BoundsOf(const PrimRef* prims, uint32_t count) {
        Bounds b;
        for (uint32_t i = 0; i < count; ++i) {
            b.box.Grow(prims[i]);
            b.centroids.GrowCentroid(prims[i]);
        }
        return b;
    }

    Box4 CentroidsOf(const PrimRef* prims, uint32_t count) {
        Box4 c;
        for (uint32_t i = 0; i < count; ++i) {
            c.GrowCentroid(prims[i]);
        }
        return c;
    }

    // The bins of one SAH split: per axis, (centroid2 - cmin) * scale truncated and clamped to
    // [0, Bins), a NaN centroid (an empty box) in bin 0. One function for binning and
    // partitioning, so both put a primitive in the same bin.
    struct Binner {
        alignas(16) float cmin[4];
        alignas(16) float scale[4];
        int bins = Bins;  // bins per axis, at most Bins
#if NCL_BVH_SSE2
        __m128i Bin(const PrimRef& p) const {
            __m128 x = _mm_mul_ps(_mm_sub_ps(Centroid2(p).v, _mm_load_ps(cmin)), _mm_load_ps(scale));
            // MAXPS gives its second operand, 0, for a NaN.
            x = _mm_min_ps(_mm_max_ps(x, _mm_setzero_ps()), _mm_set1_ps(static_cast<float>(bins - 1)));
            return _mm_cvttps_epi32(x);
        }
        void Bin(const PrimRef& p, int out[4]) const {
            _mm_storeu_si128(reinterpret_cast<__m128i*>(out), Bin(p));
        }
#else
        void Bin(const PrimRef& p, int out[4]) const {
            const F4 c = Centroid2(p);
            for (int a = 0; a < 3; ++a) {
                const float x = (c.v[a] - cmin[a]) * scale[a];
                out[a] = !(x > 0.0f) ? 0 : (x >= static_cast<float>(bins - 1) ? bins - 1 : static_cast<int>(x));
            }
            out[3] = 0;
        }
#endif
    };

    // Ranges of at least this many primitives are binned on several threads (at the top of a
    // parallel build): below it a thread's start costs about what it saves.
    constexpr uint32_t MinParallelBinPrims = 32768;

    // Ranges of at most SmallRange primitives are binned on SmallBins bins per axis.
    constexpr uint32_t SmallRange = 64;
    constexpr int SmallBins = 8;

    // The 3 x Bins bins of one split: per axis and bin, the primitives' count and boxes' union.
    struct BinSet {
        Box4 box[3][Bins];
        uint32_t count[3][Bins] = {};
        void Add(const Binner& binner, const PrimRef* prims, uint32_t n) {
            for (uint32_t i = 0; i < n; ++i) {
                const PrimRef& p = prims[i];
                alignas(16) int b[4];
                binner.Bin(p, b);
                const F4 lo = BVHDetail::Load(p.lo), hi = BVHDetail::Load(p.hi);
                for (int a = 0; a < 3; ++a) {
                    count[a][b[a]]++;
                    box[a][b[a]].lo = BVHDetail::Min(box[a][b[a]].lo, lo);
                    box[a][b[a]].hi = BVHDetail::Max(box[a][b[a]].hi, hi);
                }
            }
        }
        void Merge(const BinSet& o) {
            for (int a = 0; a < 3; ++a) {
                for (int b = 0; b < Bins; ++b) {
                    count[a][b] += o.count[a][b];
                    box[a][b].Grow(o.box[a][b]);
                }
            }
        }
    };

    // BVHBox::HalfArea of the box, bit for bit (the same products, summed in the same order)
    // without leaving the registers.
    float HalfArea(const Box4& b) {
#if NCL_BVH_SSE2
        const __m128 d = _mm_sub_ps(b.hi.v, b.lo.v);
        if ((_mm_movemask_ps(_mm_cmpge_ps(d, _mm_setzero_ps())) & 7) != 7) {
            return 0.0f;  // empty: max < min (or NaN) on some axis
        }
        const __m128 p = _mm_mul_ps(d, _mm_shuffle_ps(d, d, _MM_SHUFFLE(3, 0, 2, 1)));  // dx dy, dy dz, dz dx
        const __m128 sum = _mm_add_ss(_mm_add_ss(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(1, 1, 1, 1))),
                                      _mm_shuffle_ps(p, p, _MM_SHUFFLE(2, 2, 2, 2)));
        return _mm_cvtss_f32(sum);
#else
        return b.Box().HalfArea();
#endif
    }

    // Sorts up to 4 * LeafSize primitives by their centroid on `axis`, equal keys in their order,
    // NaN first: each record goes to its rank, counted without branches (faster than a sort or a
    // selection that branches on so few).
    void SortSmall(PrimRef* idx, uint32_t count, int axis) {
        constexpr uint32_t Max = 4 * BVH8::LeafSize;
        float key[Max];
        for (uint32_t i = 0; i < count; ++i) {
            const float c = idx[i].lo[axis] + idx[i].hi[axis];
            key[i] = c == c ? c : -Inf;
        }
        PrimRef tmp[Max];
        for (uint32_t i = 0; i < count; ++i) {
            uint32_t rank = 0;
            for (uint32_t j = 0; j < count; ++j) {
                rank += (key[j] < key[i]) | ((key[j] == key[i]) & (j < i));
            }
            tmp[rank] = idx[i];
        }
        std::copy_n(tmp, count, idx);
    }

    // Splits prims[0..count) into two non-empty parts; returns the size of the first and the
    // parts' bounds. Binned SAH on centroids (Wald 2007): the plane between bins minimising
    // A_L N_L + A_R N_R, N counted in leaf blocks.
    uint32_t SplitRange(PrimRef* idx, uint32_t count, bool median, const Bounds& bounds, unsigned threads,
                        Bounds& leftB, Bounds& rightB) {
        alignas(16) float cmin[4], cmax[4];
        BVHDetail::Store(cmin, bounds.centroids.lo);
        BVHDetail::Store(cmax, bounds.centroids.hi);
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
            if (count <= 4 * BVH8::LeafSize) {
                SortSmall(idx, count, longest);
            } else if (cmax[longest] > cmin[longest]) {
                // NaN centroids (empty boxes) order first, so that the order is strict and weak.
                auto key = [longest](const PrimRef& p) {
                    const float c = p.lo[longest] + p.hi[longest];
                    return c == c ? c : -Inf;
                };
                std::nth_element(idx, idx + mid, idx + count,
                                 [&](const PrimRef& x, const PrimRef& y) { return key(x) < key(y); });
            }
            leftB = BoundsOf(idx, mid);
            rightB = BoundsOf(idx + mid, count - mid);
            return mid;
        };
        if (median || count <= 4 * BVH8::LeafSize || !(cmax[longest] > cmin[longest])) {
            return medianSplit();
        }

        Binner binner;
        binner.bins = count <= SmallRange ? SmallBins : Bins;
        const int nb = binner.bins;
        for (int a = 0; a < 3; ++a) {
            const float extent = cmax[a] - cmin[a];
            binner.cmin[a] = cmin[a];
            binner.scale[a] = extent > 0.0f ? static_cast<float>(binner.bins) * (1.0f - 1e-6f) / extent : 0.0f;
        }
        binner.cmin[3] = binner.scale[3] = 0.0f;
        BinSet set;
        const unsigned parts = count >= MinParallelBinPrims ? std::max(1u, threads) : 1u;
        if (parts == 1) {
            set.Add(binner, idx, count);
        } else {
            // Counts add and boxes take minima and maxima, so the merged bins are those of one
            // pass whatever the split of the range.
            std::vector<BinSet> partial(parts - 1);
            std::vector<std::thread> helpers;
            helpers.reserve(parts - 1);
            for (unsigned t = 1; t < parts; ++t) {
                const uint32_t b = static_cast<uint32_t>(uint64_t{count} * t / parts);
                const uint32_t e = static_cast<uint32_t>(uint64_t{count} * (t + 1) / parts);
                helpers.emplace_back([&, t, b, e]() { partial[t - 1].Add(binner, idx + b, e - b); });
            }
            set.Add(binner, idx, static_cast<uint32_t>(count / parts));
            for (std::thread& h : helpers) {
                h.join();
            }
            for (const BinSet& p : partial) {
                set.Merge(p);
            }
        }
        Box4 (&binBox)[3][Bins] = set.box;
        uint32_t (&binCount)[3][Bins] = set.count;
        float bestCost = Inf;
        int bestAxis = -1, bestSplit = 0;
        for (int a = 0; a < 3; ++a) {
            if (binner.scale[a] == 0.0f) {
                continue;
            }
            float rightArea[Bins];
            uint32_t rightCount[Bins];
            Box4 acc;
            uint32_t n = 0;
            for (int b = nb - 1; b > 0; --b) {
                acc.Grow(binBox[a][b]);
                n += binCount[a][b];
                rightArea[b] = HalfArea(acc);
                rightCount[b] = n;
            }
            acc = Box4{};
            n = 0;
            for (int b = 0; b < nb - 1; ++b) {
                acc.Grow(binBox[a][b]);
                n += binCount[a][b];
                if (n == 0 || rightCount[b + 1] == 0) {
                    continue;
                }
                // Counted in leaf blocks, as Embree's block SAH: a split that leaves a part of
                // 5 primitives costs two blocks, so splits fall at multiples of the leaf size.
                const float cost = HalfArea(acc) * static_cast<float>(Blocks(n)) +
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
        // Partition without branches on the side (Lomuto: every record is swapped with the first
        // right one and the boundary moves past it when it goes left), which a random split would
        // mispredict half the time.
        PrimRef* lo = idx;
#if NCL_BVH_SSE2
        const __m128i split = _mm_set1_epi32(bestSplit);
        const int axisBit = 1 << bestAxis;
        for (PrimRef* p = idx; p < idx + count; ++p) {
            const PrimRef r = *p;
            const __m128i left = _mm_cmplt_epi32(binner.Bin(r), split);
            const int goesLeft = (_mm_movemask_ps(_mm_castsi128_ps(left)) & axisBit) != 0;
            *p = *lo;
            *lo = r;
            lo += goesLeft;
        }
#else
        for (PrimRef* p = idx; p < idx + count; ++p) {
            const PrimRef r = *p;
            alignas(16) int b[4];
            binner.Bin(r, b);
            *p = *lo;
            *lo = r;
            lo += b[bestAxis] < bestSplit ? 1 : 0;
        }
#endif
        const uint32_t left = static_cast<uint32_t>(lo - idx);
        if (left == 0 || left == count) {
            return medianSplit();
        }
        // The bins hold the exact boxes of their primitives, so the parts' bounds are their unions.
        leftB = Bounds{};
        rightB = Bounds{};
        for (int b = 0; b < nb; ++b) {
            (b < bestSplit ? leftB.box : rightB.box).Grow(binBox[bestAxis][b]);
        }
        // Each part's centroid bounds (its own split's extent), in a pass of their own after the
        // partition: cheaper than growing one side's bounds per record with masks inside it.
        leftB.centroids = CentroidsOf(idx, left);
        rightB.centroids = CentroidsOf(idx + left, count - left);
        return left;
    }
}

int BVHBuildDetail::SplitNode(PrimRef* prims, uint32_t begin, uint32_t end, const Bounds& bounds, int depth,
                              Range (&ch)[BVH8::NodeWidth], unsigned threads) {
    int n = 1;
    ch[0] = {begin, end, bounds, bounds.box.Box().HalfArea()};
    while (n < static_cast<int>(BVH8::NodeWidth)) {
        int pick = -1;
        for (int i = 0; i < n; ++i) {
            if (ch[i].Count() > BVH8::LeafSize && (pick < 0 || ch[i].area > ch[pick].area)) {
                pick = i;
            }
        }
        if (pick < 0) {
            break;
        }
        const Range r = ch[pick];
        Range a{r.begin, 0, {}, 0.0f}, b{0, r.end, {}, 0.0f};
        a.end = b.begin = r.begin + SplitRange(prims + r.begin, r.Count(), depth > MaxSAHDepth, r.bounds, threads,
                                                  a.bounds, b.bounds);
        a.area = a.bounds.box.Box().HalfArea();
        b.area = b.bounds.box.Box().HalfArea();
        ch[pick] = a;
        ch[n++] = b;
    }
    return n;
}
