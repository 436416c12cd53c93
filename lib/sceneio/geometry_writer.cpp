#include "octree/octree.h"
#include "sceneio/geometry_io.h"

#include <algorithm>
#include <cstring>
#include <glm/common.hpp>
#include <optional>
#include <unordered_map>

namespace rs::sceneio::detail {

namespace {

// A vertex by the bits of its position and, in a group with smooth triangles, its normal.
struct VertexKey {
    uint32_t bits[6] = {};
    bool operator==(const VertexKey& o) const {
        return std::memcmp(bits, o.bits, sizeof bits) == 0;
    }
};

struct VertexKeyHash {
    size_t operator()(const VertexKey& k) const {
        uint64_t h = 0xcbf29ce484222325ull; // FNV-1a over the six words
        for (uint32_t b : k.bits) h = (h ^ b) * 0x100000001b3ull;
        return static_cast<size_t>(h ^ (h >> 29));
    }
};

// Vertices at exactly the same place (with the same normal, where smooth triangles use
// normals) become one. Importers such as NFF's repeat every polygon's corners, and each repeat
// costs 12 bytes of the file and of the cache; a shared corner costs them once. Triangles keep
// their order and vertices the order of their first occurrence. Nothing when no two vertices
// are alike.
std::optional<scene::Group> weldVertices(const scene::Group& g) {
    bool withNormals = std::any_of(g.triangles.begin(), g.triangles.end(),
                                   [](const scene::Triangle& t) { return t.smooth; });
    if (withNormals && g.normals.size() != g.vertices.size()) return std::nullopt;
    std::unordered_map<VertexKey, uint32_t, VertexKeyHash> index;
    index.reserve(g.vertices.size());
    std::vector<uint32_t> remap(g.vertices.size());
    std::vector<uint32_t> kept;
    for (uint32_t i = 0; i < g.vertices.size(); ++i) {
        VertexKey key;
        std::memcpy(key.bits, &g.vertices[i], 12);
        if (withNormals) std::memcpy(key.bits + 3, &g.normals[i], 12);
        auto [it, added] = index.try_emplace(key, static_cast<uint32_t>(kept.size()));
        if (added) kept.push_back(i);
        remap[i] = it->second;
    }
    if (kept.size() == g.vertices.size()) return std::nullopt;
    scene::Group w;
    w.actor = g.actor;
    w.spheres = g.spheres;
    w.vertices.reserve(kept.size());
    for (uint32_t i : kept) w.vertices.push_back(g.vertices[i]);
    if (withNormals)
        for (uint32_t i : kept) w.normals.push_back(g.normals[i]);
    w.triangles = g.triangles;
    for (scene::Triangle& t : w.triangles)
        for (uint32_t& v : t.v) v = remap[v];
    return w;
}

// The geometry of a group (primitives, vertices, normals, octree) that rsc tries to keep within
// this many bytes per primitive, the target of docs/performance.md.
constexpr size_t kBytesPerPrimitiveBudget = 48;

} // namespace

octree::Octree buildOctree(const scene::Group& g, const scene::Scene& s) {
    std::vector<octree::Sphere> spheres;
    spheres.reserve(g.spheres.size());
    for (const scene::Sphere& sp : g.spheres) spheres.push_back({sp.center, sp.radius});
    std::vector<std::array<uint32_t, 3>> triangles;
    triangles.reserve(g.triangles.size());
    for (const scene::Triangle& t : g.triangles) triangles.push_back(t.v);
    octree::Options options;
    // A script's DEPTH caps the tree; without one the cost estimate chooses the depth.
    options.maxDepth =
        s.octreeDepthGiven ? std::min(s.octreeDepth, octree::kMaxScriptDepth) : octree::kMaxDepth;
    options.depthChosen = !s.octreeDepthGiven;
    options.minObjects = s.minObjects;
    return octree::build({spheres, g.vertices, triangles}, options);
}

flatbuffers::Offset<fb::Group> writeGroup(flatbuffers::FlatBufferBuilder& fbb,
                                          const scene::Group& original, const scene::Scene& s) {
    std::optional<scene::Group> welded = weldVertices(original);
    const scene::Group& g = welded ? *welded : original;
    std::vector<fb::Sphere> spheres;
    spheres.reserve(g.spheres.size());
    for (const scene::Sphere& sp : g.spheres)
        spheres.emplace_back(toFb(sp.center), sp.radius, sp.surface);
    std::vector<fb::Vec3> vertices, normals;
    vertices.reserve(g.vertices.size());
    for (const glm::vec3& v : g.vertices) vertices.push_back(toFb(v));
    bool anySmooth = std::any_of(g.triangles.begin(), g.triangles.end(),
                                 [](const scene::Triangle& t) { return t.smooth; });
    if (anySmooth)
        for (const glm::vec3& n : g.normals) normals.push_back(toFb(n));
    std::vector<fb::Triangle> triangles;
    triangles.reserve(g.triangles.size());
    for (const scene::Triangle& t : g.triangles)
        triangles.emplace_back(t.v[0], t.v[1], t.v[2], t.surface | (t.smooth ? 0x80000000u : 0u));

    octree::Octree tree = buildOctree(g, s);
    // 16-bit lists cost the walk a few per cent (docs/performance.md), so a group keeps 32-bit
    // lists while its geometry fits the budget and halves them where it would not.
    size_t primitives = spheres.size() + triangles.size();
    size_t bytes = spheres.size() * sizeof(fb::Sphere) +
                   (vertices.size() + normals.size()) * sizeof(fb::Vec3) +
                   triangles.size() * sizeof(fb::Triangle) +
                   tree.cells.size() * sizeof(fb::OctreeCell) + tree.refs.size() * sizeof(uint32_t);
    if (bytes > kBytesPerPrimitiveBudget * primitives) octree::shortenLists(tree);
    static_assert(sizeof(fb::OctreeCell) == sizeof(octree::Cell));
    std::vector<fb::OctreeCell> cells;
    cells.reserve(tree.cells.size());
    for (const octree::Cell& c : tree.cells) cells.emplace_back(c.first, c.info);
    fb::Vec3 lo = toFb(tree.bounds.lo), hi = toFb(tree.bounds.hi);
    fb::Vec3 contentLo = toFb(tree.content.lo), contentHi = toFb(tree.content.hi);
    auto refs = fbb.CreateVector(tree.refs);
    auto shortRefs = fbb.CreateVector(tree.shortRefs);
    auto cellVector = fbb.CreateVectorOfStructs(cells);
    auto octreeTable = fb::CreateOctree(
        fbb, tree.built, tree.maxDepth, tree.depth, &lo, &hi, refs, cellVector, tree.depthChosen,
        shortRefs, tree.built ? &contentLo : nullptr, tree.built ? &contentHi : nullptr);
    return fb::CreateGroup(fbb, fbb.CreateVectorOfStructs(spheres),
                           fbb.CreateVectorOfStructs(vertices), fbb.CreateVectorOfStructs(normals),
                           fbb.CreateVectorOfStructs(triangles), octreeTable,
                           g.actor ? static_cast<int32_t>(*g.actor) : -1);
}

} // namespace rs::sceneio::detail
