// sceneio: writing and checking the bounded geometry of a scene (groups: spheres, triangle
// meshes and their octree), kept apart from the rest of the scene file because it is what the
// octree work changes.
#pragma once

#include "lower/lower.h"
#include "octree/octree.h"
#include "scene/model.h"
#include "schema/scene_generated.h"

#include <glm/vec3.hpp>
#include <string>

namespace rs::sceneio::detail {

inline fb::Vec3 toFb(const glm::vec3& v) {
    return fb::Vec3(v.x, v.y, v.z);
}

// Writes a lowered group: its geometry and its octree, as lib/lower made them.
flatbuffers::Offset<fb::Group> writeGroup(flatbuffers::FlatBufferBuilder& fbb,
                                          const lower::Group& group);

// Collects the first problem found; the message says where it is.
struct Checker {
    std::string problem;
    bool operator()(bool ok, const std::string& what) {
        if (!ok && problem.empty()) problem = what;
        return ok;
    }
};

// Checks a group of a verified buffer: every sphere, vertex and triangle index in range,
// numbers finite, the octree's root and bounds. The octree's cells and references are left to
// the walk, which checks each as it meets it (docs/scene-file.md). A million triangles take a
// few milliseconds: tight loops over the arrays, a message is worked out only on failure.
void checkGroup(Checker& check, const fb::Group& g, size_t surfaces, const std::string& where);

} // namespace rs::sceneio::detail
