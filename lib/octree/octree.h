// octree: building the octree rsc stores in the scene file, and the cell geometry the traversal
// shares with it. Cells are cubes split at their midpoint into up to eight children (empty ones
// are not stored); a surface-area cost estimate decides whether a cell splits, within the depth
// the script's DEPTH allows. Planes are unbounded and stay outside.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace rs::octree {

struct Box {
    glm::vec3 lo{0.0f};
    glm::vec3 hi{0.0f};
};

// Set in Cell::info of an inner cell; its low eight bits say which children exist.
inline constexpr uint32_t kInner = 0x80000000u;
// Set in Cell::info of a leaf whose list is stored as 16-bit values in Octree::shortRefs
// (from Cell::first on): bits 0..5 hold its length (1..63), bits 6..29 a base, and value v
// stands for reference base + v. Other leaves hold their length in info and list 32-bit
// references in Octree::refs.
inline constexpr uint32_t kShort = 0x40000000u;
inline constexpr uint32_t kShortMaxCount = 63;
inline constexpr uint32_t kShortMaxBase = (1u << 24) - 1u;

// STARTRENDER DEPTH accepts 0..10.
inline constexpr uint32_t kMaxScriptDepth = 10;
// The deepest octree a scene file may hold, and the compiler's cap when the script gives no
// DEPTH. The traversal's fixed stack is sized for it.
inline constexpr uint32_t kMaxDepth = 16;

// One cell as the scene file stores it (fb::OctreeCell): inner cells name the first of their
// contiguous existing children, leaves a range of references.
struct Cell {
    uint32_t first = 0;
    uint32_t info = 0;
};

inline bool isInner(uint32_t info) {
    return (info & kInner) != 0;
}

inline bool isShortLeaf(uint32_t info) {
    return (info & (kInner | kShort)) == kShort;
}

// The number of references a leaf holds.
inline uint32_t leafCount(uint32_t info) {
    return (info & kShort) ? info & kShortMaxCount : info;
}

// shortRefs ends with this many zeros (when it is not empty), so that the walk can read every
// list in whole blocks of eight values.
inline constexpr uint32_t kShortPadding = 7;

// The values from a short list's first to the end of its last block of eight: a valid file
// holds all of them in shortRefs, and the walk treats a list that it does not as empty.
inline uint32_t shortBlocks(uint32_t count) {
    return (count + 7u) & ~7u;
}

inline uint32_t shortBase(uint32_t info) {
    return (info >> 6) & kShortMaxBase;
}

// The reference a 16-bit value of a short leaf stands for.
inline uint32_t shortRef(uint32_t value, uint32_t base) {
    return base + value;
}

// The number of set bits in an 8-bit mask, by table: baseline x86-64 has no POPCNT.
inline constexpr std::array<uint8_t, 256> kBitCount = [] {
    std::array<uint8_t, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = static_cast<uint8_t>((i & 1) + t[i / 2]);
    return t;
}();

// Where child `child` of an inner cell with existence mask `mask` sits among its siblings.
inline uint32_t childSlot(uint32_t mask, uint32_t child) {
    return kBitCount[mask & ((1u << child) - 1u)];
}

// The split plane of a cell along one axis. Builder and traversal both use exactly this float
// expression, so a child's faces are bit-identical to its parent's faces or its parent's midpoint
// and the cells tile space without gaps.
inline float midpoint(float lo, float hi) {
    return (lo + hi) * 0.5f;
}

// The box of a child cell; bit 0 of `child` selects the upper x half, bit 1 y, bit 2 z.
inline Box childBox(const Box& cell, uint32_t child) {
    Box b;
    for (int a = 0; a < 3; ++a) {
        float mid = midpoint(cell.lo[a], cell.hi[a]);
        bool upper = (child >> a) & 1u;
        b.lo[a] = upper ? mid : cell.lo[a];
        b.hi[a] = upper ? cell.hi[a] : mid;
    }
    return b;
}

inline float surfaceArea(const Box& b) {
    glm::vec3 e = b.hi - b.lo;
    return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
}

// The walk clips rays to a group's content box where the box has less than this fraction of
// the root cube's surface area. A ray that enters the cube misses the box with a probability
// of about one minus their ratio; where that is small, testing the box costs more than the
// cells it saves (docs/performance.md).
inline constexpr float kClipAreaRatio = 0.9f;

inline bool clipsToContent(const Box& cube, const Box& content) {
    return surfaceArea(content) < kClipAreaRatio * surfaceArea(cube);
}

struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
};

// The primitives of one group. References number the spheres first, then the triangles.
struct Input {
    std::span<const Sphere> spheres;
    std::span<const glm::vec3> vertices;
    std::span<const std::array<uint32_t, 3>> triangles;
};

// The expected cost of a ray that reaches a cell, in units of one ray-triangle test (four run at
// once in a leaf). A ray that reaches a cube reaches each of its children with probability 1/4,
// their surface area ratio. The defaults are the fastest of a sweep on the benchmark's meshes
// (docs/performance.md).
struct CostModel {
    float traversal = 6.0f; // visiting an inner cell: its eight children in one SIMD test
    float leaf = 2.0f;      // visiting a leaf, before its primitives
    float primitive = 1.0f; // one ray-primitive test
    // No cell splits that is smaller than this fraction of the smallest primitive in it.
    float smallestCell = 1.0f;
};

struct Options {
    uint32_t maxDepth = kMaxDepth; // DEPTH, or kMaxDepth when the compiler chooses
    uint32_t minObjects = 3;       // no octree for this many primitives or fewer
    bool depthChosen = true;       // recorded in the file: the script gave no DEPTH
    CostModel cost;
};

struct Octree {
    bool built = false; // false: MINOBJECTS or fewer primitives, test them all
    uint32_t maxDepth = 0;
    uint32_t depth = 0; // reached
    bool depthChosen = false;
    Box bounds;  // a cube holding every primitive with a margin
    Box content; // the smallest box holding every primitive (no margin, not widened)
    std::vector<Cell> cells;
    std::vector<uint32_t> refs;
    std::vector<uint16_t> shortRefs; // short leaves' lists, then kShortPadding zeros (shortenLists)
};

// Builds the octree, as RayStorm did, only for more than `minObjects` primitives. The root is a
// cube around every primitive; a primitive goes into every child it touches, by an exact
// triangle/sphere-box test widened by a small margin (so rounding never loses one); a cell
// splits where the cost model says the split pays, never deeper than `maxDepth` (at most
// kMaxDepth). Leaves list 32-bit references; leaves with the same list share it. The result
// does not depend on the number of threads building it.
Octree build(const Input& input, const Options& options);

// Stores every leaf list that fits as 16-bit values (kShort): at most kShortMaxCount
// references, the first at most kShortMaxBase, the last within 2^16 of the first. Meshes
// number neighbouring triangles close together, so nearly every list fits and the lists
// take half the bytes; the walk pays a few per cent for it (docs/performance.md). Leaves
// that shared a list still share one.
void shortenLists(Octree& tree);

// The references of a leaf, whichever way it stores them; false if its list lies outside the
// reference arrays.
bool leafRefs(const Octree& tree, const Cell& leaf, std::vector<uint32_t>& out);

// Whether triangle abc touches the closed box (separating axis test in double precision).
bool triangleTouchesBox(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                        const glm::dvec3& lo, const glm::dvec3& hi);

} // namespace rs::octree
