#include "sceneio/geometry_io.h"
#include "schema/encoding.h"

#include <algorithm>

namespace rs::sceneio::detail {

// lib/lower counts the bytes of a group by these sizes when it chooses the list width.
static_assert(sizeof(fb::Sphere) == 20 && sizeof(fb::Vec3) == 12 && sizeof(fb::Triangle) == 16);
static_assert(sizeof(fb::OctreeCell) == sizeof(octree::Cell));

flatbuffers::Offset<fb::Group> writeGroup(flatbuffers::FlatBufferBuilder& fbb,
                                          const lower::Group& lowered) {
    const scene::Group& g = lowered.geometry();
    const octree::Octree& tree = lowered.octree;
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
        triangles.emplace_back(t.v[0], t.v[1], t.v[2], fb::triangleFlags(t.surface, t.smooth));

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
