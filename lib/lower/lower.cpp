#include "lower/lower.h"

#include "math/tolerances.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace rs::lower {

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

bool anySmooth(const scene::Group& g) {
    return std::any_of(g.triangles.begin(), g.triangles.end(),
                       [](const scene::Triangle& t) { return t.smooth; });
}

// The geometry of a group (primitives, vertices, normals, octree) that rsc tries to keep within
// this many bytes per primitive, the target of docs/performance.md.
constexpr size_t kBytesPerPrimitiveBudget = 48;

// The bytes the scene file spends on each (schema/scene.fbs; the writer checks them).
constexpr size_t kSphereBytes = 20, kVec3Bytes = 12, kTriangleBytes = 16, kCellBytes = 8,
                 kRefBytes = 4;

} // namespace

SurfaceTraits surfaceTraits(const scene::Surface& s) {
    SurfaceTraits traits;
    const scene::Color& t = s.transpar;
    // NaN is not above the epsilon, and the renderer treats it as opaque too.
    traits.transmits = t.r > tolerance::kZero || t.g > tolerance::kZero || t.b > tolerance::kZero;
    // Brushes apply before textures and both see what the others left; a filter that none can
    // raise above its incoming value stays at most the surface's own.
    for (const scene::Brush& b : s.brushes) {
        texture::Effects e = texture::effects(b.mapping.type);
        traits.transmits = traits.transmits || e.filter;
        traits.bendsNormal = traits.bendsNormal || e.normal;
    }
    for (const scene::Texture& tx : s.textures) {
        texture::Effects e = texture::effects(tx.kind, tx.parameters);
        traits.transmits = traits.transmits || e.filter;
        traits.bendsNormal = traits.bendsNormal || e.normal;
    }
    return traits;
}

// Vertices at exactly the same place (with the same normal, where smooth triangles use
// normals) become one. Importers such as NFF's repeat every polygon's corners, and each repeat
// costs 12 bytes of the file and of the cache; a shared corner costs them once. Triangles keep
// their order and vertices the order of their first occurrence. Nothing when no two vertices
// are alike.
std::optional<scene::Group> weldVertices(const scene::Group& g) {
    bool withNormals = anySmooth(g);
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

Group lowerGroup(const scene::Group& model, const scene::Scene& s) {
    Group out;
    out.model = &model;
    out.welded = weldVertices(model);
    const scene::Group& g = out.geometry();
    out.octree = buildOctree(g, s);
    // 16-bit lists cost the walk a few per cent (docs/performance.md), so a group keeps 32-bit
    // lists while its geometry fits the budget and halves them where it would not.
    size_t primitives = g.spheres.size() + g.triangles.size();
    size_t normals = anySmooth(g) ? g.normals.size() : 0;
    size_t bytes = g.spheres.size() * kSphereBytes + (g.vertices.size() + normals) * kVec3Bytes +
                   g.triangles.size() * kTriangleBytes + out.octree.cells.size() * kCellBytes +
                   out.octree.refs.size() * kRefBytes;
    if (bytes > kBytesPerPrimitiveBudget * primitives) octree::shortenLists(out.octree);
    return out;
}

Program lower(const scene::Program& program) {
    Program out;
    out.model = &program;
    out.scenes.reserve(program.scenes.size());
    for (const scene::Scene& s : program.scenes) {
        Scene& ls = out.scenes.emplace_back();
        ls.model = &s;
        for (const scene::Surface& sf : s.surfaces) ls.surfaces.push_back(surfaceTraits(sf));
        ls.groups.push_back(lowerGroup(s.group, s));
        for (const scene::Group& g : s.actorGroups) ls.groups.push_back(lowerGroup(g, s));
    }
    return out;
}

} // namespace rs::lower
