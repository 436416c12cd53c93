// octree: building the octree rsc stores in the scene file (spec 7), and walking it. Cells
// split at their midpoint into eight children stored contiguously; only leaves hold
// primitive references. Planes are unbounded and stay outside.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace rs::octree {

struct Box {
    glm::vec3 lo{0.0f};
    glm::vec3 hi{0.0f};
};

// Marks an inner node in Node::count.
inline constexpr uint32_t kInner = 0xFFFFFFFFu;
// The deepest octree a scene file may hold (STARTRENDER DEPTH accepts 0..10).
inline constexpr uint32_t kMaxDepth = 10;

struct Node {
    uint32_t first = 0; // inner: index of the first child; leaf: first reference
    uint32_t count = 0; // kInner, or the number of references
};

struct Octree {
    bool built = false; // false: MINOBJECTS or fewer primitives, test them all
    uint32_t maxDepth = 0;
    uint32_t depth = 0; // reached
    Box bounds;
    std::vector<Node> nodes;
    std::vector<uint32_t> refs;
};

// Builds the octree over primitive boxes as the original did: only if there are more than
// `minObjects` primitives; the root is their union (widened where thinner than 1e-3); a cell
// splits while it holds two or more primitives and is shallower than `maxDepth`; a primitive
// goes into every child its box touches (closed intervals).
Octree build(std::span<const Box> boxes, uint32_t maxDepth, uint32_t minObjects);

// The box of a child cell; bit 0 of `child` selects the upper x half, bit 1 y, bit 2 z.
inline Box childBox(const Box& cell, uint32_t child) {
    glm::vec3 mid = (cell.lo + cell.hi) * 0.5f;
    Box b;
    for (int a = 0; a < 3; ++a) {
        bool upper = (child >> a) & 1u;
        b.lo[a] = upper ? mid[a] : cell.lo[a];
        b.hi[a] = upper ? cell.hi[a] : mid[a];
    }
    return b;
}

} // namespace rs::octree
