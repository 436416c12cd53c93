// render: the mapped scene as the kernel sees it. Geometry arrays and octrees are read in
// place from the scene file; surfaces and lights are unpacked once per render (a few dozen
// bytes each). Intersection of rays with planes, spheres and triangles (watertight, Woop,
// Benthin and Wald 2013), and the octree walk: front to back, eight children tested at once,
// conservative in rounding (Ize 2013), with a fixed stack.
#pragma once

#include "math/tolerances.h"
#include "schema/scene_generated.h"

#include <cfloat>
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace rs::render {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, 1.0f}; // unit length
};

enum class PrimitiveKind : uint8_t { None, Plane, Sphere, Triangle };

// Names one primitive of a scene.
struct PrimitiveId {
    PrimitiveKind kind = PrimitiveKind::None;
    uint32_t group = 0;
    uint32_t index = 0;
    bool operator==(const PrimitiveId&) const = default;
};

struct Hit {
    float t = 0.0f;
    PrimitiveId primitive;
    float b1 = 0.0f, b2 = 0.0f; // barycentric weights of v1 and v2 for triangles
};

// The hit point and what shading needs of the primitive there.
struct SurfacePoint {
    glm::vec3 position{0.0f};
    glm::vec3 geometricNormal{0.0f}; // unit, as the primitive defines it (not yet facing the ray)
    glm::vec3 shadingNormal{0.0f};   // unit; Phong-interpolated for smooth triangles
    uint32_t surface = 0;
    // A bound on how far `position` lies from the true point of the surface, in each
    // coordinate (surfacePoint says how each primitive works it out).
    float error = 0.0f;
};

// How far a secondary ray starts off the surface it leaves: a multiple of the bound on its hit
// point's rounding (tolerance::kSpawnFactor), on the side it leaves towards.
inline float spawnOffset(const SurfacePoint& sp) {
    return tolerance::kSpawnFactor * sp.error + FLT_MIN;
}

// Where every actor has moved its things at one time (lib/math/keyframes.h): world(t) =
// linear·world(0) + translation. Geometry bound to an actor is traced in its time-0 frame, so
// its octree never changes; rays are carried into that frame instead.
struct ActorPose {
    glm::mat3 linear{1.0f};
    glm::mat3 inverse{1.0f};
    glm::mat3 rotation{1.0f};
    glm::vec3 translation{0.0f};
    glm::vec3 scale{1.0f};

    glm::vec3 toWorld(const glm::vec3& p) const { return linear * p + translation; }
    glm::vec3 toLocal(const glm::vec3& p) const { return inverse * (p - translation); }
    // Normals keep perpendicular under non-uniform scale with the inverse transpose.
    glm::vec3 normalToWorld(const glm::vec3& n) const;
    glm::vec3 normalToLocal(const glm::vec3& n) const;
};

// The poses of all actors of a scene at one time; index = actor.
struct ScenePose {
    std::vector<ActorPose> actors;
    const ActorPose* of(int32_t actor) const {
        return actor >= 0 && static_cast<size_t>(actor) < actors.size() ? &actors[actor] : nullptr;
    }
};

struct GroupView {
    int32_t actor = -1; // moves the group, or -1
    std::span<const fb::Sphere> spheres;
    std::span<const fb::Vec3> vertices;
    std::span<const fb::Vec3> normals;
    std::span<const fb::Triangle> triangles;
    bool octreeBuilt = false;
    glm::vec3 boundsLo{0.0f}, boundsHi{0.0f};
    // Whether the walk clips rays to the content box (SceneGeometry decides from its area).
    bool clip = false;
    glm::vec3 contentLo{0.0f}, contentHi{0.0f}; // the root cube where the file has no box
    std::span<const fb::OctreeCell> cells;
    std::span<const uint32_t> refs;
    std::span<const uint16_t> shortRefs;
};

// Counts of intersection work, per thread.
struct TraceCounters {
    uint64_t nodeVisits = 0;
    uint64_t primitiveTests = 0;
};

// The intersection kernels. All of them give the same hits bit for bit.
enum class Kernels : uint8_t {
    Portable, // scalar C++
    Sse2,     // four lanes at once; any x86-64
    Avx2,     // the same, encoded for AVX2 with BMI; chosen where the processor has them
};

struct GeometryOptions {
    bool octree = true; // false: test every primitive of every group (the brute-force reference)
    // The fastest kernels to use; the build and the processor may offer only slower ones.
    Kernels kernels = Kernels::Avx2;
};

// What a shadow ray met on its segment: nothing, only surfaces that may let light through
// (the light is filtered), or one that blocks it.
enum class Occlusion : uint8_t { Clear, Filtered, Blocked };

// The primitives that shadow rays from one point towards a disk light may meet, found once for
// all of the light's samples (SceneGeometry::shadowSubset); the others are out of every such
// ray's reach. Planes, single primitives of groups without an octree, and whole groups. When
// more are in reach than it holds, `all` says to test the whole scene.
struct ShadowSubset {
    static constexpr uint32_t kCapacity = 16;
    struct Member {
        uint32_t group = 0;
        uint32_t ref = 0;   // the group's reference (spheres first, then triangles)
        bool whole = false; // the whole group, through its octree
    };
    bool all = false;
    uint32_t planeCount = 0, groupCount = 0;
    uint32_t planes[kCapacity];
    Member groups[kCapacity];

    bool empty() const { return !all && planeCount == 0 && groupCount == 0; }
    bool addPlane(uint32_t i) {
        if (planeCount == kCapacity) return !(all = true);
        planes[planeCount++] = i;
        return true;
    }
    bool addGroup(uint32_t g) { return addMember({g, 0, true}); }
    bool addPrimitive(uint32_t g, uint32_t ref) { return addMember({g, ref, false}); }
    bool addMember(Member m) {
        if (groupCount == kCapacity) return !(all = true);
        groups[groupCount++] = m;
        return true;
    }
};

struct RayData;
struct Nearest;

// The mapped geometry of one scene. Nearest hits are unique: among hits at the same distance
// the first primitive in file order wins (planes, then each group's spheres and triangles), so
// the octree finds exactly the hit that testing every primitive finds.
class SceneGeometry {
  public:
    explicit SceneGeometry(const fb::Scene& scene, GeometryOptions options = {});

    // The nearest hit with tMin < t < tMax, skipping `exclude`. `pose` places what actors move
    // (null: everything at time 0). With a subset, only its members are tested: the caller
    // knows that the ray can meet no other.
    bool intersect(const Ray& ray, float tMin, float tMax, PrimitiveId exclude, Hit& hit,
                   TraceCounters& counters, const ScenePose* pose = nullptr,
                   const ShadowSubset* subset = nullptr) const;

    // For shadow rays: what the segment tMin < t < tMax meets besides `exclude`. Blocked by a
    // primitive whose surface is opaque (`opaque[surface] != 0`; an empty span makes every
    // surface opaque, a surface past its end counts as opaque); it stops at the first such
    // blocker found, in no particular order, so it is cheaper than intersect().
    Occlusion occluded(const Ray& ray, float tMin, float tMax, PrimitiveId exclude,
                       std::span<const uint8_t> opaque, TraceCounters& counters,
                       const ScenePose* pose = nullptr, const ShadowSubset* subset = nullptr) const;

    // Into `out`, the primitives that a segment from within `slack` of `apex` to a point of the
    // disk of `lightRadius` around `lightCenter`, facing the apex, may meet, besides `exclude`.
    // Conservative: a primitive is left out only when it lies outside that cone by more than
    // the rounding of the rays' float arithmetic can make up.
    void shadowSubset(const glm::vec3& apex, float slack, const glm::vec3& lightCenter,
                      float lightRadius, PrimitiveId exclude, const ScenePose* pose,
                      ShadowSubset& out) const;

    SurfacePoint surfacePoint(const Ray& ray, const Hit& hit,
                              const ScenePose* pose = nullptr) const;

    // Whether any geometry is moved by an actor.
    bool moves() const { return moves_; }

    // The kernels that run: the fastest of those asked for that the build and processor have.
    Kernels kernels() const { return kernels_; }

  private:
    template <bool AnyHit>
    bool trace(const Ray& ray, float tMin, Nearest& best, PrimitiveId exclude,
               std::span<const uint8_t> opaque, TraceCounters& counters, const ScenePose* pose,
               const ShadowSubset* subset) const;
    template <bool AnyHit>
    bool tracePlane(uint32_t plane, const RayData& world, float tMin, Nearest& best,
                    PrimitiveId exclude, std::span<const uint8_t> opaque, TraceCounters& counters,
                    const ScenePose* pose) const;
    // A group: all of it (walking its octree if it has one), or with `only` one reference.
    template <bool AnyHit>
    bool traceGroup(uint32_t group, const Ray& ray, const RayData& world, float tMin, Nearest& best,
                    PrimitiveId exclude, std::span<const uint8_t> opaque, TraceCounters& counters,
                    const ScenePose* pose, const uint32_t* only) const;
    // A plane as it stands in `pose`.
    fb::Plane planeAt(uint32_t index, const ScenePose* pose) const;

    std::span<const fb::Plane> planes_;
    std::span<const int32_t> planeActors_; // empty, or one per plane
    bool moves_ = false;
    std::vector<GroupView> groups_;
    bool useOctree_ = true;
    bool fullRays_ = true; // rays need their inverse direction and shear (RayData)
    Kernels kernels_ = Kernels::Portable;
};

template <class T> std::span<const T> spanOf(const flatbuffers::Vector<const T*>* v) {
    if (!v || v->size() == 0) return {};
    return {reinterpret_cast<const T*>(v->Data()), v->size()};
}

inline glm::vec3 toGlm(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

} // namespace rs::render
