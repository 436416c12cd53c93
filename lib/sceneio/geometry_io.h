// sceneio: writing and checking the bounded geometry of a scene (groups: spheres, triangle
// meshes and their octree), kept apart from the rest of the scene file because it is what the
// octree work changes.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "scene/model.h"
#include "schema/scene_generated.h"

namespace rs::sceneio::detail {

inline fb::Vec3 toFb(const glm::vec3& v) { return fb::Vec3(v.x, v.y, v.z); }

// Writes a group with its octree, built for the scene's DEPTH and MINOBJECTS.
flatbuffers::Offset<fb::Group> writeGroup(flatbuffers::FlatBufferBuilder& fbb, const scene::Group& g,
                                          const scene::Scene& s);

// Collects the first problem found; the message says where it is.
struct Checker {
    std::string problem;
    bool operator()(bool ok, const std::string& what) {
        if (!ok && problem.empty()) problem = what;
        return ok;
    }
};

// Checks a group of a verified buffer: every index in range, numbers finite, the octree's
// shape (children after their parent, at most octree::kMaxDepth deep).
void checkGroup(Checker& check, const fb::Group& g, size_t surfaces, const std::string& where);

} // namespace rs::sceneio::detail
