#include <algorithm>

#include <glm/common.hpp>

#include "octree/octree.h"
#include "sceneio/geometry_io.h"

namespace rs::sceneio::detail {

namespace {

std::vector<octree::Box> primitiveBoxes(const scene::Group& g) {
    std::vector<octree::Box> boxes;
    boxes.reserve(g.spheres.size() + g.triangles.size());
    for (const scene::Sphere& s : g.spheres)
        boxes.push_back({s.center - glm::vec3(s.radius), s.center + glm::vec3(s.radius)});
    for (const scene::Triangle& t : g.triangles) {
        const glm::vec3 &a = g.vertices[t.v[0]], &b = g.vertices[t.v[1]], &c = g.vertices[t.v[2]];
        boxes.push_back({glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))});
    }
    return boxes;
}

} // namespace

flatbuffers::Offset<fb::Group> writeGroup(flatbuffers::FlatBufferBuilder& fbb,
                                          const scene::Group& g, const scene::Scene& s) {
    std::vector<fb::Sphere> spheres;
    for (const scene::Sphere& sp : g.spheres)
        spheres.emplace_back(toFb(sp.center), sp.radius, sp.surface);
    std::vector<fb::Vec3> vertices, normals;
    for (const glm::vec3& v : g.vertices) vertices.push_back(toFb(v));
    bool anySmooth = std::any_of(g.triangles.begin(), g.triangles.end(),
                                 [](const scene::Triangle& t) { return t.smooth; });
    if (anySmooth)
        for (const glm::vec3& n : g.normals) normals.push_back(toFb(n));
    std::vector<fb::Triangle> triangles;
    for (const scene::Triangle& t : g.triangles)
        triangles.emplace_back(t.v[0], t.v[1], t.v[2], t.surface | (t.smooth ? 0x80000000u : 0u));

    octree::Octree tree = octree::build(primitiveBoxes(g), s.octreeDepth, s.minObjects);
    std::vector<fb::OctreeNode> nodes;
    nodes.reserve(tree.nodes.size());
    for (const octree::Node& n : tree.nodes) nodes.emplace_back(n.first, n.count);
    fb::Vec3 lo = toFb(tree.bounds.lo), hi = toFb(tree.bounds.hi);
    auto octreeTable = fb::CreateOctree(fbb, tree.built, tree.maxDepth, tree.depth, &lo, &hi,
                                        fbb.CreateVectorOfStructs(nodes), fbb.CreateVector(tree.refs));
    return fb::CreateGroup(fbb, fbb.CreateVectorOfStructs(spheres), fbb.CreateVectorOfStructs(vertices),
                           fbb.CreateVectorOfStructs(normals), fbb.CreateVectorOfStructs(triangles),
                           octreeTable);
}

} // namespace rs::sceneio::detail
