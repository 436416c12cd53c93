#include "render/geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "octree/octree.h"

namespace rs::render {

namespace {

// Per-ray constants of the watertight triangle test (Woop, Benthin, Wald 2013): the axis the
// ray is dominant along becomes z, the shear maps the ray onto the +z axis.
struct WatertightRay {
    int kx, ky, kz;
    float sx, sy, sz;
    glm::vec3 inverse; // 1/direction, for the octree's slab tests

    explicit WatertightRay(const glm::vec3& d) : inverse(1.0f / d) {
        glm::vec3 a = glm::abs(d);
        kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
        kx = (kz + 1) % 3;
        ky = (kx + 1) % 3;
        if (d[kz] < 0.0f) std::swap(kx, ky); // keep the winding, so the sign tests below hold
        sx = d[kx] / d[kz];
        sy = d[ky] / d[kz];
        sz = 1.0f / d[kz];
    }
};

bool intersectTriangle(const WatertightRay& w, const Ray& ray, const glm::vec3& p0,
                       const glm::vec3& p1, const glm::vec3& p2, float tMin, float tMax, float& t,
                       float& b1, float& b2) {
    glm::vec3 a = p0 - ray.origin, b = p1 - ray.origin, c = p2 - ray.origin;
    float ax = a[w.kx] - w.sx * a[w.kz], ay = a[w.ky] - w.sy * a[w.kz];
    float bx = b[w.kx] - w.sx * b[w.kz], by = b[w.ky] - w.sy * b[w.kz];
    float cx = c[w.kx] - w.sx * c[w.kz], cy = c[w.ky] - w.sy * c[w.kz];
    float u = cx * by - cy * bx;
    float v = ax * cy - ay * cx;
    float ww = bx * ay - by * ax;
    // On an edge the single-precision products can round to zero on both sides; redo them in
    // double, which decides the edge consistently for both triangles sharing it.
    if (u == 0.0f || v == 0.0f || ww == 0.0f) {
        u = static_cast<float>(double(cx) * double(by) - double(cy) * double(bx));
        v = static_cast<float>(double(ax) * double(cy) - double(ay) * double(cx));
        ww = static_cast<float>(double(bx) * double(ay) - double(by) * double(ax));
    }
    if ((u < 0.0f || v < 0.0f || ww < 0.0f) && (u > 0.0f || v > 0.0f || ww > 0.0f)) return false;
    float det = u + v + ww;
    if (det == 0.0f) return false;
    float az = w.sz * a[w.kz], bz = w.sz * b[w.kz], cz = w.sz * c[w.kz];
    float tScaled = u * az + v * bz + ww * cz;
    float inv = 1.0f / det;
    float hitT = tScaled * inv;
    if (!(hitT > tMin && hitT < tMax)) return false;
    t = hitT;
    b1 = v * inv;
    b2 = ww * inv;
    return true;
}

bool intersectSphere(const fb::Sphere& s, const Ray& ray, float tMin, float tMax, float& t) {
    // In double: a far-away sphere would lose the discriminant to cancellation in float.
    glm::dvec3 f = glm::dvec3(ray.origin) - glm::dvec3(toGlm(s.center()));
    glm::dvec3 d(ray.direction);
    double b = glm::dot(f, d);
    double r = s.radius();
    glm::dvec3 perpendicular = f - b * d;
    double disc = r * r - glm::dot(perpendicular, perpendicular);
    if (disc < 0.0) return false;
    double root = std::sqrt(disc);
    double t0 = -b - root, t1 = -b + root;
    if (t0 > tMin && t0 < tMax) {
        t = static_cast<float>(t0);
        return t > tMin;
    }
    if (t1 > tMin && t1 < tMax) {
        t = static_cast<float>(t1);
        return t > tMin && t < tMax;
    }
    return false;
}

bool intersectPlane(const fb::Plane& p, const Ray& ray, float tMin, float tMax, float& t) {
    glm::vec3 n = toGlm(p.normal());
    float denom = glm::dot(n, ray.direction);
    if (denom == 0.0f) return false;
    float hitT = glm::dot(n, toGlm(p.point()) - ray.origin) / denom;
    if (!(hitT > tMin && hitT < tMax)) return false;
    t = hitT;
    return true;
}

// Slab test; NaN-safe for rays that run exactly along a slab face (inf * 0).
bool intersectBox(const glm::vec3& lo, const glm::vec3& hi, const Ray& ray, const glm::vec3& inv,
                  float tMin, float tMax, float& tEnter, float& tExit) {
    float t0 = tMin, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
        float n = (lo[a] - ray.origin[a]) * inv[a];
        float f = (hi[a] - ray.origin[a]) * inv[a];
        if (n > f) std::swap(n, f);
        // Rounding can put a hit a hair outside its cell; widen the exit by a few ulps.
        f *= 1.0f + 4.0f * FLT_EPSILON;
        t0 = n > t0 ? n : t0; // NaN compares false and leaves t0 alone
        t1 = f < t1 ? f : t1;
        if (t0 > t1) return false;
    }
    tEnter = t0;
    tExit = t1;
    return true;
}

} // namespace

struct RayConstants : WatertightRay {
    using WatertightRay::WatertightRay;
};

SceneGeometry::SceneGeometry(const fb::Scene& scene) : planes_(spanOf(scene.planes())) {
    for (const fb::Group* g : *scene.groups()) {
        GroupView v;
        v.spheres = spanOf(g->spheres());
        v.vertices = spanOf(g->vertices());
        v.normals = spanOf(g->normals());
        v.triangles = spanOf(g->triangles());
        const fb::Octree& o = *g->octree();
        v.octreeBuilt = o.built();
        v.boundsLo = toGlm(*o.bounds_min());
        v.boundsHi = toGlm(*o.bounds_max());
        v.nodes = spanOf(o.nodes());
        if (o.refs() && o.refs()->size() > 0) v.refs = {o.refs()->data(), o.refs()->size()};
        groups_.push_back(v);
    }
}

bool SceneGeometry::intersectPrimitive(uint32_t g, uint32_t ref, const Ray& ray,
                                       const RayConstants& w, float tMin, float& tMax,
                                       PrimitiveId exclude, Hit& hit) const {
    const GroupView& gv = groups_[g];
    if (ref < gv.spheres.size()) {
        PrimitiveId id{PrimitiveKind::Sphere, g, ref};
        float t;
        if (id == exclude || !intersectSphere(gv.spheres[ref], ray, tMin, tMax, t)) return false;
        tMax = t;
        hit = {t, id, 0.0f, 0.0f};
        return true;
    }
    uint32_t index = ref - static_cast<uint32_t>(gv.spheres.size());
    PrimitiveId id{PrimitiveKind::Triangle, g, index};
    if (id == exclude) return false;
    const fb::Triangle& tri = gv.triangles[index];
    float t, b1, b2;
    if (!intersectTriangle(w, ray, toGlm(gv.vertices[tri.v0()]), toGlm(gv.vertices[tri.v1()]),
                           toGlm(gv.vertices[tri.v2()]), tMin, tMax, t, b1, b2))
        return false;
    tMax = t;
    hit = {t, id, b1, b2};
    return true;
}

bool SceneGeometry::intersectGroup(uint32_t g, const Ray& ray, const RayConstants& w, float tMin,
                                   float& tMax, PrimitiveId exclude, Hit& hit,
                                   TraceCounters& counters) const {
    const GroupView& gv = groups_[g];
    bool found = false;
    uint32_t primitives = static_cast<uint32_t>(gv.spheres.size() + gv.triangles.size());
    if (!gv.octreeBuilt) {
        for (uint32_t r = 0; r < primitives; ++r) {
            ++counters.primitiveTests;
            found |= intersectPrimitive(g, r, ray, w, tMin, tMax, exclude, hit);
        }
        return found;
    }
    const glm::vec3& inv = w.inverse;
    struct Entry {
        uint32_t node;
        octree::Box cell;
        float tEnter;
    };
    // Depth is at most octree::kMaxDepth (checked when the file is opened); each level
    // leaves at most seven siblings on the stack.
    Entry stack[8 * octree::kMaxDepth + 8];
    int top = 0;
    float tEnter, tExit;
    octree::Box root{gv.boundsLo, gv.boundsHi};
    if (!intersectBox(root.lo, root.hi, ray, inv, tMin, tMax, tEnter, tExit)) return false;
    stack[top++] = {0, root, tEnter};
    // Children are visited nearest first: flipping the child bits by the ray's direction
    // signs orders them so that no cell comes before one that hides it.
    uint32_t mask = (ray.direction.x < 0 ? 1u : 0u) | (ray.direction.y < 0 ? 2u : 0u) |
                    (ray.direction.z < 0 ? 4u : 0u);
    while (top > 0) {
        Entry e = stack[--top];
        if (e.tEnter > tMax) continue;
        ++counters.nodeVisits;
        const fb::OctreeNode& node = gv.nodes[e.node];
        if (node.count() != octree::kInner) {
            for (uint32_t i = 0; i < node.count(); ++i) {
                ++counters.primitiveTests;
                found |= intersectPrimitive(g, gv.refs[node.first() + i], ray, w, tMin, tMax,
                                            exclude, hit);
            }
            continue;
        }
        // Push far children first so the nearest is popped first.
        for (int k = 7; k >= 0; --k) {
            uint32_t child = static_cast<uint32_t>(k) ^ mask;
            octree::Box box = octree::childBox(e.cell, child);
            float cEnter, cExit;
            if (intersectBox(box.lo, box.hi, ray, inv, tMin, tMax, cEnter, cExit))
                stack[top++] = {node.first() + child, box, cEnter};
        }
    }
    return found;
}

bool SceneGeometry::intersect(const Ray& ray, float tMin, float tMax, PrimitiveId exclude,
                              Hit& hit, TraceCounters& counters) const {
    bool found = false;
    for (uint32_t i = 0; i < planes_.size(); ++i) {
        PrimitiveId id{PrimitiveKind::Plane, 0, i};
        float t;
        ++counters.primitiveTests;
        if (id != exclude && intersectPlane(planes_[i], ray, tMin, tMax, t)) {
            tMax = t;
            hit = {t, id, 0.0f, 0.0f};
            found = true;
        }
    }
    RayConstants w(ray.direction);
    for (uint32_t g = 0; g < groups_.size(); ++g)
        found |= intersectGroup(g, ray, w, tMin, tMax, exclude, hit, counters);
    return found;
}

SurfacePoint SceneGeometry::surfacePoint(const Ray& ray, const Hit& hit) const {
    SurfacePoint sp;
    sp.position = ray.origin + hit.t * ray.direction;
    const PrimitiveId& id = hit.primitive;
    switch (id.kind) {
    case PrimitiveKind::Plane: {
        const fb::Plane& p = planes_[id.index];
        sp.geometricNormal = sp.shadingNormal = toGlm(p.normal());
        sp.surface = p.surface();
        break;
    }
    case PrimitiveKind::Sphere: {
        const fb::Sphere& s = groups_[id.group].spheres[id.index];
        sp.geometricNormal = sp.shadingNormal = glm::normalize(sp.position - toGlm(s.center()));
        sp.surface = s.surface();
        break;
    }
    case PrimitiveKind::Triangle: {
        const GroupView& gv = groups_[id.group];
        const fb::Triangle& t = gv.triangles[id.index];
        glm::vec3 p0 = toGlm(gv.vertices[t.v0()]), p1 = toGlm(gv.vertices[t.v1()]),
                  p2 = toGlm(gv.vertices[t.v2()]);
        // The barycentric point is more accurate than origin + t·direction.
        float b0 = 1.0f - hit.b1 - hit.b2;
        sp.position = b0 * p0 + hit.b1 * p1 + hit.b2 * p2;
        sp.geometricNormal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
        sp.shadingNormal = sp.geometricNormal;
        if (t.surface_flags() & 0x80000000u) {
            glm::vec3 n = b0 * toGlm(gv.normals[t.v0()]) + hit.b1 * toGlm(gv.normals[t.v1()]) +
                          hit.b2 * toGlm(gv.normals[t.v2()]);
            float len = glm::length(n);
            if (len > 0.0f) sp.shadingNormal = n / len;
        }
        sp.surface = t.surface_flags() & 0x7FFFFFFFu;
        break;
    }
    case PrimitiveKind::None: break;
    }
    return sp;
}

} // namespace rs::render
