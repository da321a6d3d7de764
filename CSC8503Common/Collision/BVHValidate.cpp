#include "BVH.h"

#include <algorithm>
#include <vector>

using namespace NCL::CSC8503;

namespace {
    // `outer` holds `inner` (an empty inner box is held by anything).
    bool Holds(const BVHBox& outer, const BVHBox& inner) {
        if (inner.IsEmpty()) {
            return true;
        }
        for (int a = 0; a < 3; ++a) {
            if (!(outer.min[a] <= inner.min[a] && outer.max[a] >= inner.max[a])) {
                return false;
            }
        }
        return true;
    }

    std::string Lane(uint32_t node, uint32_t lane) {
        return "node " + std::to_string(node) + " lane " + std::to_string(lane);
    }
}

bool BVH8::Validate(std::string& error) const {
    if (nodes.empty()) {
        if (!leaves.empty()) {
            error = "no nodes but " + std::to_string(leaves.size()) + " leaf blocks";
            return false;
        }
        return true;
    }
    if (!dirtyLeaves.empty()) {
        error = std::to_string(dirtyLeaves.size()) + " leaf blocks changed since the last Refit()";
        return false;
    }
    if (nodes[0].parent != NoPrimitive) {
        error = "the root has a parent";
        return false;
    }
    if (leafParent.size() != leaves.size()) {
        error = "leaf parent table size " + std::to_string(leafParent.size()) + " for " +
                std::to_string(leaves.size()) + " leaf blocks";
        return false;
    }
    std::vector<uint32_t> leafSeen(leaves.size(), 0);
    std::vector<uint32_t> nodeSeen(nodes.size(), 0);
    struct Item {
        uint32_t node;
        int depth;
    };
    std::vector<Item> todo{{0, 1}};
    nodeSeen[0] = 1;
    while (!todo.empty()) {
        const Item it = todo.back();
        todo.pop_back();
        if (it.depth > MaxDepth) {
            error = "node " + std::to_string(it.node) + " at depth " + std::to_string(it.depth) + ", past MaxDepth";
            return false;
        }
        const Node& n = nodes[it.node];
        for (uint32_t i = 0; i < NodeWidth; ++i) {
            const uint32_t code = it.node << 3 | i;
            const BVHBox lane = GetLane(code);
            const int32_t c = n.child[i];
            if (c >= 0) {
                const uint32_t child = static_cast<uint32_t>(c);
                if (child <= it.node || child >= nodes.size()) {
                    error = Lane(it.node, i) + ": child node " + std::to_string(child) + " not after it in pre-order";
                    return false;
                }
                if (nodeSeen[child]++) {
                    error = "node " + std::to_string(child) + " reached twice";
                    return false;
                }
                if (nodes[child].parent != code) {
                    error = "node " + std::to_string(child) + ": parent link does not point back to " + Lane(it.node, i);
                    return false;
                }
                if (!Holds(lane, NodeUnion(child))) {
                    error = Lane(it.node, i) + ": box does not hold node " + std::to_string(child);
                    return false;
                }
                todo.push_back({child, it.depth + 1});
                continue;
            }
            const uint32_t leafCode = ~static_cast<uint32_t>(c);
            const uint32_t leaf = leafCode >> 3;
            const uint32_t count = leafCode & 7u;
            if (count == 0) {
                if (!lane.IsEmpty()) {
                    error = Lane(it.node, i) + ": no child, but a box that rays can pass";
                    return false;
                }
                continue;
            }
            if (count > LeafSize || leaf >= leaves.size()) {
                error = Lane(it.node, i) + ": bad leaf code (block " + std::to_string(leaf) + ", count " +
                        std::to_string(count) + ")";
                return false;
            }
            if (leafSeen[leaf]++) {
                error = "leaf block " + std::to_string(leaf) + " reached twice";
                return false;
            }
            if (leafParent[leaf] != code) {
                error = "leaf block " + std::to_string(leaf) + ": parent link does not point back to " + Lane(it.node, i);
                return false;
            }
            if (!Holds(lane, LeafUnion(leaf))) {
                error = Lane(it.node, i) + ": box does not hold leaf block " + std::to_string(leaf);
                return false;
            }
        }
    }
    for (size_t n = 0; n < nodes.size(); ++n) {
        if (!nodeSeen[n]) {
            error = "node " + std::to_string(n) + " is not reached from the root";
            return false;
        }
    }
    for (size_t l = 0; l < leaves.size(); ++l) {
        if (!leafSeen[l]) {
            error = "leaf block " + std::to_string(l) + " is not reached from the root";
            return false;
        }
    }
    return true;
}

int BVH8::Depth() const {
    if (nodes.empty()) {
        return 0;
    }
    // Pre-order: a parent comes before its children, so one forward pass fills every depth.
    std::vector<int> depth(nodes.size(), 1);
    int deepest = 1;
    for (size_t n = 1; n < nodes.size(); ++n) {
        depth[n] = depth[nodes[n].parent >> 3] + 1;
        deepest = std::max(deepest, depth[n]);
    }
    return deepest;
}
