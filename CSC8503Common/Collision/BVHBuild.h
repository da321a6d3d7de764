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

    // A primitive during the build: its centroid, input index and box (lane 3 unused), moved as
    // the ranges are partitioned so that every pass reads memory in order. 16-byte rows, so that
    // the binning works on four lanes at a time.
    struct alignas(16) PrimRef {
        float c[3];
        uint32_t id;
        float lo[4];
        float hi[4];
    };

    using BVHDetail::F4;

    struct Box4 {
        F4 lo = BVHDetail::Splat(Inf);
        F4 hi = BVHDetail::Splat(-Inf);
        void Grow(const PrimRef& p) {
            lo = BVHDetail::Min(lo, BVHDetail::Load(p.lo));
            hi = BVHDetail::Max(hi, BVHDetail::Load(p.hi));
        }
        // Lane 3 holds the id's bits and is never read.
        void GrowCentroid(const PrimRef& p) {
            const F4 c = BVHDetail::Load(p.c);
            lo = BVHDetail::Min(lo, c);
            hi = BVHDetail::Max(hi, c);
        }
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

    // A range's bounds: its boxes' union, and the bounds of its centroids (the binning's extent),
    // computed where the range is made so that no split scans its range for them again.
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
