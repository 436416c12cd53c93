// bench: the benchmark's scenes, identical for every tool: procedural bumpy tori of a given
// triangle count and the Standard Procedural Databases scenes through the NFF importer, each as
// a scene program (one mesh group, a camera, one shadow-casting point light) and as POV-Ray text.
#pragma once

#include "scene/model.h"

#include <cstdint>
#include <optional>
#include <string>

namespace rs::bench {

struct BenchScene {
    std::string name;
    scene::Program program; // one scene, one job
    glm::vec3 light{0.0f};
};

// A bumpy torus of about `triangles` triangles, filling most of a width x height picture.
BenchScene torusScene(uint32_t triangles, uint32_t width, uint32_t height);

// An SPD scene (NFF) through rs::import; nothing when the file cannot be read.
std::optional<BenchScene> nffScene(const std::string& path, std::string* error);

// The same scene for POV-Ray 3.7: the mesh as mesh2, spheres, the camera and the light, with
// RayStorm's default surface (diffuse, Phong highlight, no reflection).
std::string povrayScene(const BenchScene& scene);

} // namespace rs::bench
