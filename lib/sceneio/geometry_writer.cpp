#include "octree/octree.h"
#include "sceneio/geometry_io.h"

#include <algorithm>
#include <glm/common.hpp>

namespace rs::sceneio::detail {

octree::Octree buildOctree(const scene::Group& g, const scene::Scene& s) {
    std::vector<octree::Sphere> spheres;
    spheres.reserve(g.spheres.size());
    for (const scene::Sphere& sp : g.spheres) spheres.push_back({sp.center, sp.radius});
    std::vector<std::array<uint32_t, 3>> triangles;
    triangles.reserve(g.triangles.size());
    for (const scene::Triangle& t : g.triangles) triangles.push_back(t.v);
    octree::Options options;
    // A script's DEPTH caps the tree; without one the cost estimate chooses the depth.
    options.maxDepth = s.octreeDepthGiven ? std::min(s.octreeDepth, octree::kMaxScriptDepth) : octree::kMaxDepth;
    options.depthChosen = !s.octreeDepthGiven;
    options.minObjects = s.minObjects;
    return octree::build({spheres, g.vertices, triangles}, options);
}

flatbuffers::Offset<fb::Group> writeGroup(flatbuffers::FlatBufferBuilder& fbb,
                                          const scene::Group& g, const scene::Scene& s) {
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
    static_assert(sizeof(fb::OctreeCell) == sizeof(octree::Cell));
    std::vector<fb::OctreeCell> cells;
    cells.reserve(tree.cells.size());
    for (const octree::Cell& c : tree.cells) cells.emplace_back(c.first, c.info);
    fb::Vec3 lo = toFb(tree.bounds.lo), hi = toFb(tree.bounds.hi);
    auto refs = fbb.CreateVector(tree.refs);
    auto cellVector = fbb.CreateVectorOfStructs(cells);
    auto octreeTable = fb::CreateOctree(fbb, tree.built, tree.maxDepth, tree.depth, &lo, &hi, refs,
                                        cellVector, tree.depthChosen);
    return fb::CreateGroup(fbb, fbb.CreateVectorOfStructs(spheres),
                           fbb.CreateVectorOfStructs(vertices), fbb.CreateVectorOfStructs(normals),
                           fbb.CreateVectorOfStructs(triangles), octreeTable, g.actor ? static_cast<int32_t>(*g.actor) : -1);
}

} // namespace rs::sceneio::detail
