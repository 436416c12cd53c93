#include "octree/octree.h"

#include <algorithm>

#include <glm/common.hpp>

namespace rs::octree {

namespace {

bool overlaps(const Box& a, const Box& b) {
    for (int k = 0; k < 3; ++k)
        if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
    return true;
}

struct Builder {
    std::span<const Box> boxes;
    uint32_t maxDepth;
    Octree& tree;

    // Fills node `index` (already allocated) with the primitives `prims` inside `cell`.
    void fill(uint32_t index, const Box& cell, std::vector<uint32_t> prims, uint32_t depth) {
        tree.depth = std::max(tree.depth, depth);
        if (prims.size() < 2 || depth >= maxDepth) {
            tree.nodes[index].first = static_cast<uint32_t>(tree.refs.size());
            tree.nodes[index].count = static_cast<uint32_t>(prims.size());
            tree.refs.insert(tree.refs.end(), prims.begin(), prims.end());
            return;
        }
        uint32_t first = static_cast<uint32_t>(tree.nodes.size());
        tree.nodes.resize(tree.nodes.size() + 8);
        tree.nodes[index].first = first;
        tree.nodes[index].count = kInner;
        for (uint32_t child = 0; child < 8; ++child) {
            Box box = childBox(cell, child);
            std::vector<uint32_t> inside;
            for (uint32_t p : prims)
                if (overlaps(boxes[p], box)) inside.push_back(p);
            fill(first + child, box, std::move(inside), depth + 1);
        }
    }
};

} // namespace

Octree build(std::span<const Box> boxes, uint32_t maxDepth, uint32_t minObjects) {
    Octree tree;
    tree.maxDepth = std::min(maxDepth, kMaxDepth);
    if (boxes.size() <= minObjects || boxes.empty()) return tree;
    tree.built = true;
    Box root = boxes[0];
    for (const Box& b : boxes) {
        root.lo = glm::min(root.lo, b.lo);
        root.hi = glm::max(root.hi, b.hi);
    }
    for (int k = 0; k < 3; ++k) {
        if (root.hi[k] - root.lo[k] < 1e-3f) {
            root.lo[k] -= 1e-3f;
            root.hi[k] += 1e-3f;
        }
    }
    tree.bounds = root;
    tree.nodes.resize(1);
    std::vector<uint32_t> all(boxes.size());
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    Builder{boxes, tree.maxDepth, tree}.fill(0, root, std::move(all), 0);
    return tree;
}

} // namespace rs::octree
