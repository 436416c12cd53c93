#include "octree/octree.h"

#include "math/tolerances.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <memory>
#include <tbb/parallel_for.h>
#include <unordered_map>

namespace rs::octree {

bool triangleTouchesBox(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                        const glm::dvec3& lo, const glm::dvec3& hi) {
    glm::dvec3 center = (lo + hi) * 0.5, half = (hi - lo) * 0.5;
    glm::dvec3 v[3] = {glm::dvec3(a) - center, glm::dvec3(b) - center, glm::dvec3(c) - center};
    // Separating axes: the box's faces, the triangle's plane, and the nine cross products of
    // a box axis with a triangle edge. Touching (equality) counts as overlap.
    for (int k = 0; k < 3; ++k) {
        double mn = std::min({v[0][k], v[1][k], v[2][k]}),
               mx = std::max({v[0][k], v[1][k], v[2][k]});
        if (mn > half[k] || mx < -half[k]) return false;
    }
    glm::dvec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    glm::dvec3 n = glm::cross(e[0], e[1]);
    double d = glm::dot(n, v[0]);
    double r = half.x * std::abs(n.x) + half.y * std::abs(n.y) + half.z * std::abs(n.z);
    if (d > r || d < -r) return false;
    for (const glm::dvec3& edge : e) {
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 unit(0.0);
            unit[k] = 1.0;
            glm::dvec3 axis = glm::cross(unit, edge);
            double p0 = glm::dot(axis, v[0]), p1 = glm::dot(axis, v[1]), p2 = glm::dot(axis, v[2]);
            double radius =
                half.x * std::abs(axis.x) + half.y * std::abs(axis.y) + half.z * std::abs(axis.z);
            if (std::min({p0, p1, p2}) > radius || std::max({p0, p1, p2}) < -radius) return false;
        }
    }
    return true;
}

namespace {

// Cells with more references than this build their children in parallel.
constexpr size_t kParallelRefs = 4096;
// Cells with more references than this are split further even when one split alone does not
// pay, as long as it separates some of them.
constexpr size_t kAlwaysExplore = 16;

// A cell of the tree under construction.
struct Node {
    uint8_t mask = 0; // inner: the children that exist
    std::array<std::unique_ptr<Node>, 8> children;
    std::vector<uint32_t> refs; // leaf
    double cost = 0.0;
};

std::vector<Box> primitiveBoxes(const Input& input) {
    std::vector<Box> boxes;
    boxes.reserve(input.spheres.size() + input.triangles.size());
    for (const Sphere& s : input.spheres)
        boxes.push_back({s.center - glm::vec3(s.radius), s.center + glm::vec3(s.radius)});
    for (const auto& t : input.triangles) {
        const glm::vec3 &a = input.vertices[t[0]], &b = input.vertices[t[1]],
                        &c = input.vertices[t[2]];
        boxes.push_back({glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))});
    }
    return boxes;
}

class Builder {
  public:
    Builder(const Input& input, const Options& options, const std::vector<Box>& boxes,
            double margin, bool oneSide)
        : in_(input), options_(options), margin_(margin), oneSide_(oneSide), boxes_(boxes) {
        sizes_.reserve(boxes.size());
        for (const Box& b : boxes) {
            glm::vec3 e = b.hi - b.lo;
            sizes_.push_back(std::max({e.x, e.y, e.z}));
        }
    }

    std::unique_ptr<Node> build(const Box& cell, uint32_t level, std::vector<uint32_t> refs) {
        auto node = std::make_unique<Node>();
        const CostModel& c = options_.cost;
        double n = static_cast<double>(refs.size());
        double leafCost = c.leaf + n * c.primitive;
        node->cost = leafCost;
        // Cells much smaller than every primitive in them only chase the primitives' shared
        // vertices and edges: the cost model would keep splitting there down to the depth cap.
        float smallest = INFINITY;
        for (uint32_t ref : refs) smallest = std::min(smallest, sizes_[ref]);
        float cellSize = cell.hi.x - cell.lo.x;
        if (level >= options_.maxDepth || refs.size() <= 1 ||
            cellSize < options_.cost.smallestCell * smallest) {
            node->refs = std::move(refs);
            return node;
        }
        std::array<std::vector<uint32_t>, 8> lists;
        distribute(cell, refs, lists);
        // Explore below this cell when one split already pays with leaves for children, or
        // when the cell is big and the split separates something (a split that pays only two
        // levels down needs that); the costs of what was built then decide, bottom up.
        double greedy = c.traversal;
        size_t largest = 0;
        for (const auto& l : lists)
            if (!l.empty()) {
                greedy += 0.25 * (c.leaf + double(l.size()) * c.primitive);
                largest = std::max(largest, l.size());
            }
        bool explore = greedy < leafCost || (refs.size() > kAlwaysExplore && largest < refs.size());
        if (!explore) {
            node->refs = std::move(refs);
            return node;
        }
        auto buildChild = [&](uint32_t child) {
            if (!lists[child].empty())
                node->children[child] =
                    build(childBox(cell, child), level + 1, std::move(lists[child]));
        };
        if (refs.size() > kParallelRefs)
            tbb::parallel_for(0u, 8u, buildChild);
        else
            for (uint32_t child = 0; child < 8; ++child) buildChild(child);
        double split = c.traversal;
        for (const auto& child : node->children)
            if (child) split += 0.25 * child->cost;
        if (split < leafCost) {
            node->cost = split;
            for (uint32_t child = 0; child < 8; ++child)
                if (node->children[child]) node->mask |= static_cast<uint8_t>(1u << child);
        } else {
            for (auto& child : node->children) child.reset();
            node->refs = std::move(refs);
        }
        return node;
    }

  private:
    // Sorts each reference into every child it touches; the lists stay in ascending order.
    void distribute(const Box& cell, const std::vector<uint32_t>& refs,
                    std::array<std::vector<uint32_t>, 8>& lists) const {
        glm::vec3 mid(midpoint(cell.lo.x, cell.hi.x), midpoint(cell.lo.y, cell.hi.y),
                      midpoint(cell.lo.z, cell.hi.z));
        std::array<Box, 8> childBoxes;
        for (uint32_t child = 0; child < 8; ++child) childBoxes[child] = childBox(cell, child);
        for (uint32_t ref : refs) {
            const Box& b = boxes_[ref];
            // Which halves the primitive's box reaches along each axis (bit 0 lower, 1 upper).
            // A triangle wholly on one side of a split plane, touching it at most, goes to that
            // side only (see oneSide_); one lying in the plane goes to the lower side.
            bool triangle = ref >= in_.spheres.size();
            uint32_t sides[3];
            for (int a = 0; a < 3; ++a) {
                sides[a] = (b.lo[a] <= mid[a] + margin_ ? 1u : 0u) |
                           (b.hi[a] >= mid[a] - margin_ ? 2u : 0u);
                if (oneSide_ && triangle) {
                    if (b.hi[a] <= mid[a])
                        sides[a] &= 1u;
                    else if (b.lo[a] >= mid[a])
                        sides[a] &= 2u;
                }
            }
            uint32_t candidates = 0;
            for (uint32_t child = 0; child < 8; ++child) {
                bool ok = true;
                for (int a = 0; a < 3; ++a) ok = ok && (sides[a] & (1u << ((child >> a) & 1u)));
                if (ok) candidates |= 1u << child;
            }
            if (kBitCount[candidates] == 1) {
                for (uint32_t child = 0; child < 8; ++child)
                    if (candidates & (1u << child)) lists[child].push_back(ref);
                continue;
            }
            for (uint32_t child = 0; child < 8; ++child)
                if ((candidates & (1u << child)) && touches(ref, childBoxes[child]))
                    lists[child].push_back(ref);
        }
    }

    // Exact overlap with the box widened by the margin.
    bool touches(uint32_t ref, const Box& box) const {
        glm::dvec3 lo = glm::dvec3(box.lo) - margin_, hi = glm::dvec3(box.hi) + margin_;
        if (ref < in_.spheres.size()) {
            const Sphere& s = in_.spheres[ref];
            glm::dvec3 c(s.center);
            glm::dvec3 nearest = glm::clamp(c, lo, hi);
            double r = double(s.radius) + margin_;
            glm::dvec3 d = c - nearest;
            return glm::dot(d, d) <= r * r;
        }
        const auto& t = in_.triangles[ref - in_.spheres.size()];
        return triangleTouchesBox(in_.vertices[t[0]], in_.vertices[t[1]], in_.vertices[t[2]], lo,
                                  hi);
    }

    const Input& in_;
    const Options& options_;
    double margin_;
    // Whether a triangle that only touches a split plane from one side may stay out of the
    // cells on the other side. The margin exists for rays that hit a triangle through
    // rounding while passing just outside it; such a ray passes within a few ulps of the
    // triangle's side of the plane, and the walk visits every cell within 2^-18 of the root's
    // crossing times of the ray, which is at least 2^-19 of the root's side in space. Where
    // the scene's centre lies within one side of the world origin, that widening covers the
    // test's rounding (taken as four ulps of the coordinates and of the ray's offset) about
    // twice over, so the cells on the triangle's own side are always visited.
    bool oneSide_;
    const std::vector<Box>& boxes_;
    std::vector<float> sizes_; // the largest extent of each primitive's box
};

// Leaves with the same references share one list in `refs`: the leaves along a long thin
// primitive, or beside a large one, often hold exactly the same few.
class LeafLists {
  public:
    explicit LeafLists(Octree& tree) : tree_(tree) {}

    // The leaf cell for `list`, appending the list unless an equal one is there already.
    Cell place(const std::vector<uint32_t>& list) {
        uint64_t h = 1469598103934665603ull ^ list.size(); // FNV-1a over the references
        for (uint32_t r : list) h = (h ^ r) * 1099511628211ull;
        auto [lo, hi] = seen_.equal_range(h);
        for (auto it = lo; it != hi; ++it)
            if (std::equal(list.begin(), list.end(), tree_.refs.begin() + it->second))
                return {it->second, static_cast<uint32_t>(list.size())};
        uint32_t first = static_cast<uint32_t>(tree_.refs.size());
        tree_.refs.insert(tree_.refs.end(), list.begin(), list.end());
        seen_.emplace(h, first);
        return {first, static_cast<uint32_t>(list.size())};
    }

  private:
    Octree& tree_;
    std::unordered_multimap<uint64_t, uint32_t> seen_; // list hash -> where it starts
};

// Lays the tree out depth first: every inner cell's existing children form one block, and a
// child's own block follows the blocks of the cells before it.
void layout(const Node& node, uint32_t slot, uint32_t level, Octree& tree, LeafLists& lists) {
    if (!node.mask) {
        tree.cells[slot] = lists.place(node.refs);
        tree.depth = std::max(tree.depth, level);
        return;
    }
    uint32_t block = static_cast<uint32_t>(tree.cells.size());
    tree.cells.resize(block + kBitCount[node.mask]);
    tree.cells[slot] = {block, kInner | node.mask};
    uint32_t k = 0;
    for (const auto& child : node.children)
        if (child) layout(*child, block + k++, level + 1, tree, lists);
}

} // namespace

void shortenLists(Octree& tree) {
    std::vector<uint32_t> refs;
    // Short leaves stay where they are; the padding moves to the end again.
    std::vector<uint16_t> shortRefs = std::move(tree.shortRefs);
    if (!shortRefs.empty()) shortRefs.resize(shortRefs.size() - kShortPadding);
    std::unordered_map<uint32_t, Cell> moved; // where a 32-bit list started -> its new leaf
    for (Cell& cell : tree.cells) {
        if (isInner(cell.info) || isShortLeaf(cell.info)) continue;
        auto [it, fresh] = moved.try_emplace(cell.first);
        if (fresh) {
            auto list = tree.refs.begin() + cell.first;
            uint32_t count = cell.info, base = count ? list[0] : 0;
            bool fits = count >= 1 && count <= kShortMaxCount && base <= kShortMaxBase &&
                        list[count - 1] - base <= 0xFFFFu;
            if (fits) {
                it->second = {static_cast<uint32_t>(shortRefs.size()), kShort | base << 6 | count};
                for (uint32_t i = 0; i < count; ++i)
                    shortRefs.push_back(static_cast<uint16_t>(list[i] - base));
            } else {
                it->second = {static_cast<uint32_t>(refs.size()), count};
                refs.insert(refs.end(), list, list + count);
            }
        }
        cell = it->second;
    }
    if (!shortRefs.empty()) shortRefs.resize(shortRefs.size() + kShortPadding, 0);
    tree.refs = std::move(refs);
    tree.shortRefs = std::move(shortRefs);
}

bool leafRefs(const Octree& tree, const Cell& leaf, std::vector<uint32_t>& out) {
    uint32_t count = leafCount(leaf.info);
    if (isInner(leaf.info)) return false;
    if (!isShortLeaf(leaf.info)) {
        if (uint64_t{leaf.first} + count > tree.refs.size()) return false;
        out.insert(out.end(), tree.refs.begin() + leaf.first,
                   tree.refs.begin() + leaf.first + count);
        return true;
    }
    if (uint64_t{leaf.first} + shortBlocks(count) > tree.shortRefs.size()) return false;
    uint32_t base = shortBase(leaf.info);
    for (uint32_t i = 0; i < count; ++i)
        out.push_back(shortRef(tree.shortRefs[leaf.first + i], base));
    return true;
}

Octree build(const Input& input, const Options& options) {
    Octree tree;
    tree.maxDepth = std::min(options.maxDepth, kMaxDepth);
    tree.depthChosen = options.depthChosen;
    size_t count = input.spheres.size() + input.triangles.size();
    if (count <= options.minObjects || count == 0) return tree;
    tree.built = true;

    Options capped = options;
    capped.maxDepth = tree.maxDepth;
    std::vector<Box> boxes = primitiveBoxes(input);
    Box bounds = boxes[0];
    for (const Box& b : boxes) {
        bounds.lo = glm::min(bounds.lo, b.lo);
        bounds.hi = glm::max(bounds.hi, b.hi);
    }
    tree.content = bounds;
    // RayStorm widens an extent thinner than tolerance::kThinExtent by as much on each side.
    for (int a = 0; a < 3; ++a) {
        if (bounds.hi[a] - bounds.lo[a] < tolerance::kThinExtent) {
            bounds.lo[a] -= tolerance::kThinExtent;
            bounds.hi[a] += tolerance::kThinExtent;
        }
    }
    // A primitive within this margin of a cell counts as touching it. It covers the rounding
    // of the ray-triangle test (a few float ulps of the scene's size), so no ray that brute
    // force finds hitting a triangle can pass only through cells without it.
    glm::vec3 extent = bounds.hi - bounds.lo;
    float size = std::max({extent.x, extent.y, extent.z});
    glm::vec3 magnitude = glm::max(glm::abs(bounds.lo), glm::abs(bounds.hi));
    float scale = std::max({size, magnitude.x, magnitude.y, magnitude.z});
    double margin = std::ldexp(double(scale), tolerance::kCellMarginExponent);
    // The root is a cube, so every cell is one and each child has a quarter of its parent's
    // surface area.
    float side = size + 4.0f * static_cast<float>(margin);
    tree.bounds.lo = bounds.lo - glm::vec3(2.0f * static_cast<float>(margin));
    tree.bounds.hi = tree.bounds.lo + glm::vec3(side);

    glm::vec3 centre = (tree.bounds.lo + tree.bounds.hi) * 0.5f;
    bool oneSide = std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z)}) <= side;
    Builder builder(input, capped, boxes, margin, oneSide);
    std::vector<uint32_t> all(count);
    for (uint32_t i = 0; i < count; ++i) all[i] = i;
    std::unique_ptr<Node> root = builder.build(tree.bounds, 0, std::move(all));
    tree.cells.resize(1);
    LeafLists lists(tree);
    layout(*root, 0, 0, tree, lists);
    return tree;
}

} // namespace rs::octree
