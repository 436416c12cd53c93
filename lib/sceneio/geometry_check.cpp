#include <cmath>

#include "octree/octree.h"
#include "sceneio/geometry_io.h"

namespace rs::sceneio::detail {

namespace {

bool finite(const fb::Vec3* v) {
    return v && std::isfinite(v->x()) && std::isfinite(v->y()) && std::isfinite(v->z());
}
bool finite(float f) { return std::isfinite(f); }
template <class T> size_t sizeOf(const flatbuffers::Vector<T>* v) { return v ? v->size() : 0; }

} // namespace

void checkGroup(Checker& check, const fb::Group& g, size_t surfaces, const std::string& where) {
    size_t vertices = sizeOf(g.vertices()), normals = sizeOf(g.normals());
    if (g.spheres())
        for (size_t i = 0; i < g.spheres()->size(); ++i) {
            const fb::Sphere* s = g.spheres()->Get(static_cast<flatbuffers::uoffset_t>(i));
            std::string at = where + " sphere " + std::to_string(i);
            check(finite(&s->center()) && finite(s->radius()) && s->radius() > 0, at + " has a bad centre or radius");
            check(s->surface() < surfaces, at + " names surface " + std::to_string(s->surface()) + " of " + std::to_string(surfaces));
        }
    if (g.vertices())
        for (const fb::Vec3* v : *g.vertices()) check(finite(v), where + " has a vertex that is not finite");
    if (g.normals())
        for (const fb::Vec3* v : *g.normals()) check(finite(v), where + " has a normal that is not finite");
    check(normals == 0 || normals == vertices, where + " has " + std::to_string(normals) + " normals for " + std::to_string(vertices) + " vertices");
    size_t triangles = sizeOf(g.triangles());
    if (g.triangles())
        for (size_t i = 0; i < triangles; ++i) {
            const fb::Triangle* t = g.triangles()->Get(static_cast<flatbuffers::uoffset_t>(i));
            std::string at = where + " triangle " + std::to_string(i);
            check(t->v0() < vertices && t->v1() < vertices && t->v2() < vertices, at + " has a vertex index out of range");
            check((t->surface_flags() & 0x7FFFFFFFu) < surfaces, at + " names a surface out of range");
            check(!(t->surface_flags() & 0x80000000u) || normals == vertices, at + " is smooth but the group has no normals");
        }
    const fb::Octree& o = *g.octree();
    if (!o.built()) return;
    size_t primitives = sizeOf(g.spheres()) + triangles;
    size_t nodes = sizeOf(o.nodes()), refs = sizeOf(o.refs());
    check(nodes >= 1, where + " octree has no root");
    check(finite(o.bounds_min()) && finite(o.bounds_max()), where + " octree bounds are not finite");
    for (int a = 0; a < 3; ++a) {
        float lo = a == 0 ? o.bounds_min()->x() : a == 1 ? o.bounds_min()->y() : o.bounds_min()->z();
        float hi = a == 0 ? o.bounds_max()->x() : a == 1 ? o.bounds_max()->y() : o.bounds_max()->z();
        check(lo <= hi, where + " octree bounds are inverted");
    }
    if (!check.problem.empty() || nodes == 0) return;
    // Children always come after their parent, so walking the nodes in order gives every
    // node's depth and a corrupt file cannot make traversal loop or overflow its stack.
    std::vector<uint8_t> depth(nodes, 0);
    for (size_t i = 0; i < nodes && check.problem.empty(); ++i) {
        const fb::OctreeNode* n = o.nodes()->Get(static_cast<flatbuffers::uoffset_t>(i));
        std::string at = where + " octree node " + std::to_string(i);
        if (n->count() == octree::kInner) {
            if (!check(n->first() > i && n->first() <= nodes - 8 && nodes >= 8, at + " has children out of range")) break;
            if (!check(depth[i] < octree::kMaxDepth, at + " is deeper than " + std::to_string(octree::kMaxDepth))) break;
            for (uint32_t c = 0; c < 8; ++c)
                depth[n->first() + c] = std::max<uint8_t>(depth[n->first() + c], depth[i] + 1);
        } else {
            if (!check(n->first() <= refs && n->count() <= refs - n->first(), at + " has references out of range")) break;
        }
    }
    if (o.refs())
        for (uint32_t r : *o.refs()) {
            if (!check(r < primitives, where + " octree references primitive " + std::to_string(r) + " of " + std::to_string(primitives))) break;
        }
}

} // namespace rs::sceneio::detail
