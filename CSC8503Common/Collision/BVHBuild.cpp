// BVH8::Build (BVH.h): binned SAH over PrimRefs, serial or on several threads with the same tree.
//
// The parallel build splits the top of the tree on the calling thread, builds the subtrees below
// it as independent tasks (disjoint ranges of the primitive array, each into its own node array),
// and splices them into one array in the depth-first pre-order the serial recursion produces.
// Every split decision depends only on its range's primitives and depth, so the tree is the same
// whatever the thread count. Leaf blocks and the slot order are written once, at the end, from
// the partitioned primitives: only ranges are recorded during the recursion.
#include "BVHBuild.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <memory>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif

using namespace NCL::CSC8503;
using namespace NCL::CSC8503::BVHBuildDetail;

namespace {
    // Builds of fewer primitives run on the calling thread: starting threads would cost more.
    constexpr size_t MinParallelPrims = 8192;

    BVH8::Node MakeNode(const Range* ch, int n, uint32_t parentCode) {
        BVH8::Node node;
        node.parent = parentCode;
        for (uint32_t& p : node.pad) {
            p = 0;
        }
        for (int i = 0; i < static_cast<int>(BVH8::NodeWidth); ++i) {
            const BVHBox b = i < n ? ch[i].bounds.box.Box() : BVHBox::Empty();
            for (int a = 0; a < 3; ++a) {
                node.bounds[a][i] = b.min[a];
                node.bounds[a + 3][i] = b.max[a];
            }
            node.child[i] = -1;
        }
        return node;
    }

    // A (sub)tree as the recursion makes it: nodes in pre-order, and per leaf block the range of
    // primitives it takes and the lane that points to it; indices local to the tree.
    struct Tree {
        struct LeafRange {
            uint32_t begin, count;
        };
        std::vector<BVH8::Node> nodes;
        std::vector<LeafRange> leafRanges;
        std::vector<uint32_t> leafParent;
    };

    int32_t AddLeaf(Tree& t, const Range& r, uint32_t parentCode) {
        const uint32_t leafIndex = static_cast<uint32_t>(t.leafRanges.size());
        t.leafRanges.push_back({r.begin, r.Count()});
        t.leafParent.push_back(parentCode);
        return ~static_cast<int32_t>(leafIndex << 3 | r.Count());
    }

    int32_t BuildSubtree(PrimRef* prims, Tree& t, const Range& r, uint32_t parentCode, int depth) {
        Range ch[BVH8::NodeWidth];
        const int n = SplitNode(prims, r.begin, r.end, r.bounds, depth, ch);
        const uint32_t nodeIndex = static_cast<uint32_t>(t.nodes.size());
        t.nodes.push_back(MakeNode(ch, n, parentCode));
        for (int i = 0; i < n; ++i) {
            const uint32_t code = nodeIndex << 3 | static_cast<uint32_t>(i);
            const int32_t c = ch[i].Count() <= BVH8::LeafSize ? AddLeaf(t, ch[i], code)
                                                              : BuildSubtree(prims, t, ch[i], code, depth + 1);
            t.nodes[nodeIndex].child[i] = c;
        }
        return static_cast<int32_t>(nodeIndex);
    }

    // The parallel build's top: nodes split on the calling thread, whose children are leaves,
    // further top nodes or tasks (subtrees built apart).
    struct TopNode {
        Range ch[BVH8::NodeWidth];
        int n = 0;
        int depth = 0;
        int32_t kid[BVH8::NodeWidth];  // >= 0: a top node; -1: a leaf block; <= -2: task -(kid + 2)
    };
    struct Task {
        Range range;
        int depth;
        Tree tree;
    };

    // Ranges above `taskSize` primitives are split further at the top; smaller ones become tasks.
    // `threads` bin the top's large ranges.
    int32_t ExpandTop(PrimRef* prims, const Range& r, int depth, uint32_t taskSize, unsigned threads,
                      std::vector<TopNode>& top, std::vector<Task>& tasks) {
        const int32_t index = static_cast<int32_t>(top.size());
        top.emplace_back();
        TopNode t;
        t.depth = depth;
        t.n = SplitNode(prims, r.begin, r.end, r.bounds, depth, t.ch, threads);
        for (int i = 0; i < t.n; ++i) {
            const Range& c = t.ch[i];
            if (c.Count() <= BVH8::LeafSize) {
                t.kid[i] = -1;
            } else if (c.Count() > taskSize) {
                t.kid[i] = ExpandTop(prims, c, depth + 1, taskSize, threads, top, tasks);
            } else {
                t.kid[i] = -2 - static_cast<int32_t>(tasks.size());
                tasks.push_back({c, depth + 1, {}});
            }
        }
        top[static_cast<size_t>(index)] = t;
        return index;
    }

    // Appends a task's subtree to `out` under the lane `parentCode`; returns its root's index.
    int32_t Append(Tree& out, const Tree& sub, uint32_t parentCode) {
        const uint32_t baseNode = static_cast<uint32_t>(out.nodes.size());
        const uint32_t baseLeaf = static_cast<uint32_t>(out.leafRanges.size());
        for (size_t k = 0; k < sub.nodes.size(); ++k) {
            BVH8::Node node = sub.nodes[k];
            node.parent = k == 0 ? parentCode : node.parent + (baseNode << 3);
            for (int32_t& c : node.child) {
                if (c >= 0) {
                    c += static_cast<int32_t>(baseNode);
                } else if ((~static_cast<uint32_t>(c) & 7u) != 0) {  // a leaf block; empty lanes stay -1
                    c = static_cast<int32_t>(~(~static_cast<uint32_t>(c) + (baseLeaf << 3)));
                }
            }
            out.nodes.push_back(node);
        }
        out.leafRanges.insert(out.leafRanges.end(), sub.leafRanges.begin(), sub.leafRanges.end());
        for (const uint32_t p : sub.leafParent) {
            out.leafParent.push_back(p + (baseNode << 3));
        }
        return static_cast<int32_t>(baseNode);
    }

    // Emits top node `t` and everything below it into `out` in the serial recursion's order.
    int32_t Splice(Tree& out, const std::vector<TopNode>& top, const std::vector<Task>& tasks, size_t t,
                   uint32_t parentCode) {
        const TopNode& tn = top[t];
        const uint32_t nodeIndex = static_cast<uint32_t>(out.nodes.size());
        out.nodes.push_back(MakeNode(tn.ch, tn.n, parentCode));
        for (int i = 0; i < tn.n; ++i) {
            const uint32_t code = nodeIndex << 3 | static_cast<uint32_t>(i);
            int32_t c;
            if (tn.kid[i] == -1) {
                c = AddLeaf(out, tn.ch[i], code);
            } else if (tn.kid[i] >= 0) {
                c = Splice(out, top, tasks, static_cast<size_t>(tn.kid[i]), code);
            } else {
                c = Append(out, tasks[static_cast<size_t>(-2 - tn.kid[i])].tree, code);
            }
            out.nodes[nodeIndex].child[i] = c;
        }
        return static_cast<int32_t>(nodeIndex);
    }

    // shrink_to_fit, the new array's pages mapped in one call.
    template <class T>
    void ShrinkToFit(std::vector<T>& v) {
        if (v.capacity() == v.size()) {
            return;
        }
        std::vector<T> exact;
        exact.reserve(v.size());
        PrepareForFirstWrite(exact.data(), sizeof(T) * v.size());
        exact.assign(v.begin(), v.end());
        v.swap(exact);
    }

    struct FreeDeleter {
        void operator()(void* p) const { std::free(p); }
    };

    // Runs fn(part) for part in [0, parts), part 0 on the calling thread.
    template <class Fn>
    void RunParts(unsigned parts, Fn&& fn) {
        std::vector<std::thread> helpers;
        helpers.reserve(parts > 0 ? parts - 1 : 0);
        for (unsigned p = 1; p < parts; ++p) {
            helpers.emplace_back([&fn, p]() { fn(p); });
        }
        fn(0u);
        for (std::thread& t : helpers) {
            t.join();
        }
    }
}

void NCL::CSC8503::PrepareForFirstWrite(const void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // Small arrays take few faults; the calls would cost about as much.
    if (bytes < (size_t{64} << 10)) {
        return;
    }
    // The whole pages the range touches: the kernel backs each 2 MiB-aligned stretch of them with
    // a huge page. Both calls are advice: a kernel without them leaves the faults to the writes.
    constexpr uintptr_t Page = 4096;
    const uintptr_t begin = reinterpret_cast<uintptr_t>(p) & ~(Page - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(p) + bytes + Page - 1) & ~(Page - 1);
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#if defined(MADV_POPULATE_WRITE)
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#endif
#else
    (void)p;
    (void)bytes;
#endif
}

void BVH8::Build(std::span<const BVHBox> boxes, std::vector<uint32_t>& order, const BuildOptions& options) {
    Clear();
    order.clear();
    if (boxes.empty()) {
        return;
    }
    assert(boxes.size() < PrimRef::MaxPrims);
    const uint32_t n = static_cast<uint32_t>(boxes.size());
    unsigned threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    threads = boxes.size() < MinParallelPrims ? 1u : std::min(threads, 64u);

    // Every field is written below, so the array is left uninitialised. From a megabyte on, whole
    // 2 MiB pages, so that all of it can be huge pages (it lives only for the build); below that,
    // cache lines (a fresh 2 MiB page to clear would cost a small build many times its work).
    constexpr size_t Huge = size_t{2} << 20;
    const size_t exactBytes = sizeof(PrimRef) * n;
    const size_t alignment = exactBytes >= (size_t{1} << 20) ? Huge : size_t{64};
    const size_t primBytes = (exactBytes + alignment - 1) & ~(alignment - 1);
    std::unique_ptr<PrimRef, FreeDeleter> primArray(static_cast<PrimRef*>(std::aligned_alloc(alignment, primBytes)));
    if (!primArray) {
        throw std::bad_alloc();
    }
    PrimRef* prims = primArray.get();
    PrepareForFirstWrite(prims, primBytes);
    std::vector<Bounds> partBounds(threads);
    RunParts(threads, [&](unsigned part) {
        const uint32_t begin = static_cast<uint32_t>(uint64_t{n} * part / threads);
        const uint32_t end = static_cast<uint32_t>(uint64_t{n} * (part + 1) / threads);
        Bounds b;
        for (uint32_t i = begin; i < end; ++i) {
            const BVHBox& box = boxes[i];
            PrimRef& p = prims[i];
            const bool empty = box.IsEmpty();
            for (int a = 0; a < 3; ++a) {
                p.lo[a] = empty ? Inf : box.min[a];
                p.hi[a] = empty ? -Inf : box.max[a];
            }
            p.SetId(i);
            p.hi[3] = 0.0f;
            b.box.Grow(p);
            b.centroids.GrowCentroid(p);
        }
        partBounds[part] = b;
    });
    Range root{0, n, {}, 0.0f};
    for (const Bounds& b : partBounds) {
        root.bounds.box.Grow(b.box);
        root.bounds.centroids.Grow(b.centroids);
    }

    Tree tree;
    if (threads == 1) {
        // Room for the usual counts (about n / 19 nodes and n / 3.8 leaf blocks for boxes of
        // similar sizes), mapped in one call each (PrepareForFirstWrite: on a virtual machine a
        // page's first write can cost microseconds); a larger tree grows them as push_back would.
        tree.nodes.reserve(n / 12 + 4);
        tree.leafRanges.reserve(n / 3 + 4);
        tree.leafParent.reserve(n / 3 + 4);
        PrepareForFirstWrite(tree.nodes.data(), sizeof(Node) * tree.nodes.capacity());
        PrepareForFirstWrite(tree.leafRanges.data(), sizeof(Tree::LeafRange) * tree.leafRanges.capacity());
        PrepareForFirstWrite(tree.leafParent.data(), sizeof(uint32_t) * tree.leafParent.capacity());
        BuildSubtree(prims, tree, root, NoPrimitive, 0);
        ShrinkToFit(tree.nodes);
        ShrinkToFit(tree.leafParent);
    } else {
        // Enough tasks that the threads, taking the largest first, finish close together.
        std::vector<TopNode> top;
        std::vector<Task> tasks;
        ExpandTop(prims, root, 0, std::max<uint32_t>(n / (2 * threads), 4 * LeafSize), threads, top, tasks);
        std::vector<uint32_t> byCost(tasks.size());
        for (uint32_t i = 0; i < byCost.size(); ++i) {
            byCost[i] = i;
        }
        std::stable_sort(byCost.begin(), byCost.end(), [&](uint32_t a, uint32_t b) {
            return tasks[a].range.Count() > tasks[b].range.Count();
        });
        std::atomic<size_t> next{0};
        RunParts(threads, [&](unsigned) {
            for (size_t k; (k = next.fetch_add(1, std::memory_order_relaxed)) < byCost.size();) {
                Task& t = tasks[byCost[k]];
                t.tree.nodes.reserve(t.range.Count() / 16 + 4);
                t.tree.leafRanges.reserve(t.range.Count() / 3 + 4);
                t.tree.leafParent.reserve(t.range.Count() / 3 + 4);
                BuildSubtree(prims, t.tree, t.range, NoPrimitive, t.depth);
            }
        });
        size_t nodeCount = top.size(), leafCount = 0;
        for (const TopNode& t : top) {
            for (int i = 0; i < t.n; ++i) {
                leafCount += t.kid[i] == -1 ? 1 : 0;
            }
        }
        for (const Task& t : tasks) {
            nodeCount += t.tree.nodes.size();
            leafCount += t.tree.leafRanges.size();
        }
        tree.nodes.reserve(nodeCount);
        PrepareForFirstWrite(tree.nodes.data(), sizeof(Node) * nodeCount);
        tree.leafRanges.reserve(leafCount);
        tree.leafParent.reserve(leafCount);
        Splice(tree, top, tasks, 0, NoPrimitive);
    }
    nodes = std::move(tree.nodes);
    leafParent = std::move(tree.leafParent);

    // Leaf blocks and slots from the partitioned primitives, in leaf order.
    const size_t leafCount = tree.leafRanges.size();
    leaves.reserve(leafCount);
    PrepareForFirstWrite(leaves.data(), sizeof(Leaf) * leafCount);
    leaves.resize(leafCount);
    order.reserve(leafCount * 4);
    PrepareForFirstWrite(order.data(), sizeof(uint32_t) * leafCount * 4);
    order.resize(leafCount * 4);
    RunParts(threads, [&](unsigned part) {
        const size_t begin = leafCount * part / threads, end = leafCount * (part + 1) / threads;
        for (size_t l = begin; l < end; ++l) {
            const Tree::LeafRange r = tree.leafRanges[l];
            Leaf& leaf = leaves[l];
            for (uint32_t i = 0; i < 4; ++i) {
                const bool used = i < r.count;
                const PrimRef& p = prims[r.begin + (used ? i : 0)];
                for (int a = 0; a < 3; ++a) {
                    leaf.bounds[a][i] = used ? p.lo[a] : Inf;
                    leaf.bounds[a + 3][i] = used ? p.hi[a] : -Inf;
                }
                order[l * 4 + i] = used ? p.Id() : NoPrimitive;
            }
        }
    });
    leafDirty.assign(leaves.size(), 0);
    builtCost = SAHCost();
}
