#pragma once
// The parts of BVH8::Build (BVH.h) shared by its two files: the primitive records the build moves
// and the node split (BVHBuildSplit.cpp), used by the serial and the parallel recursion
// (BVHBuild.cpp). Internal to the Collision library.
#include "BVH.h"

#include <cstdint>
#include <limits>

namespace NCL::CSC8503::BVHBuildDetail {
    constexpr float Inf = std::numeric_limits<float>::infinity();
    constexpr int Bins = 16;
    // Past this depth splits are medians, so the depth stays below BVH8::MaxDepth (Traverse's
    // stack bound, NodeWidth - 1 entries per level): 40 SAH levels plus at most 32 median levels,
    // each of which at least halves a range (a node's first split halves its whole range).
    constexpr int MaxSAHDepth = 40;
    static_assert(MaxSAHDepth + 32 <= BVH8::MaxDepth, "the build must stay within the traversal stack");

    inline uint32_t Blocks(uint32_t n) { return (n + BVH8::LeafSize - 1) / BVH8::LeafSize; }

    // A primitive during the build: its box, with the input index in the lane after min (so that
    // a row loads as four lanes, lane 3 never read), moved as the ranges are partitioned so that
    // every pass reads memory in order. 32 bytes, two per cache line. An empty input box is
    // stored as (+inf, -inf), which never grows a union; its centroid (below) is then NaN.
    struct alignas(16) PrimRef {
        float lo[3];
        uint32_t idBits;  // Id(): stored with bit 30 flipped, so that the lane is a normal float
        float hi[4];      // hi[3] = 0

        // Arithmetic on a subnormal lane (what a small index is, read as a float) takes a slow
        // microcode path on x86; bit 30 set makes the exponent at least 128 and, for indices below
        // MaxPrims, below 255 (neither infinity nor NaN).
        static constexpr uint32_t IdFlip = 1u << 30;
        static constexpr uint32_t MaxPrims = 1u << 29;
        void SetId(uint32_t i) { idBits = i ^ IdFlip; }
        uint32_t Id() const { return idBits ^ IdFlip; }
    };
    static_assert(sizeof(PrimRef) == 32, "two records per cache line");

    using BVHDetail::F4;

    // Twice the centroid, lo + hi: the binning's coordinate (a scale of the centroid, so the same
    // splits). Lane 3 is not a coordinate.
    inline F4 Centroid2(const PrimRef& p) {
#if NCL_BVH_SSE2
        return {_mm_add_ps(_mm_load_ps(p.lo), _mm_load_ps(p.hi))};
#else
        return {{p.lo[0] + p.hi[0], p.lo[1] + p.hi[1], p.lo[2] + p.hi[2], 0.0f}};
#endif
    }

    struct Box4 {
        F4 lo = BVHDetail::Splat(Inf);
        F4 hi = BVHDetail::Splat(-Inf);
        void Grow(const PrimRef& p) {
            lo = BVHDetail::Min(lo, BVHDetail::Load(p.lo));
            hi = BVHDetail::Max(hi, BVHDetail::Load(p.hi));
        }
        // The centroid first: Min and Max give their second operand for a NaN, so an empty
        // primitive's centroid is left out.
        void GrowCentroid(F4 c) {
            lo = BVHDetail::Min(c, lo);
            hi = BVHDetail::Max(c, hi);
        }
        void GrowCentroid(const PrimRef& p) { GrowCentroid(Centroid2(p)); }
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

    // A range's bounds: its boxes' union, and the bounds of its doubled centroids (the binning's
    // extent), computed where the range is made so that no split scans its range for them again.
    struct Bounds {
        Box4 box;
        Box4 centroids;
    };

    struct Range {
        uint32_t begin, end;
        Bounds bounds;
        float area;
        uint32_t Count() const { return end - begin; }
    };

    // Splits a node's range [begin, end) of prims into up to NodeWidth children (ranges of prims,
    // which it partitions in place) by splitting the largest-area child with more than LeafSize
    // primitives until there are NodeWidth; returns the child count. A function of the range's
    // primitives and the depth only; `threads` may bin its large ranges.
    int SplitNode(PrimRef* prims, uint32_t begin, uint32_t end, const Bounds& bounds, int depth,
                  Range (&ch)[BVH8::NodeWidth], unsigned threads = 1);
}
