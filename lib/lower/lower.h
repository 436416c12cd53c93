// lower: the compiler's stage between the scene model and the scene file. It makes every
// decision the file records and the renderer relies on: each group's vertices welded, its octree
// built and its reference lists' width chosen, and what each surface needs of the renderer
// (can it let light through, does it bend the normal). The writer (lib/sceneio) only writes
// what this returns, so the build can be run, timed and tested without a file.
#pragma once

#include "octree/octree.h"
#include "scene/model.h"

#include <optional>
#include <vector>

namespace rs::lower {

// What a surface can do at a hit, decided from its attributes, brushes and textures. The
// renderer takes the short path where a trait is false (docs/scene-file.md).
struct SurfaceTraits {
    // Light can pass through it somewhere (TRANSPAR above RayStorm's epsilon, a FILTER brush, or
    // a texture with a filter colour): a shadow ray that meets it must look at its colour.
    // False: it blocks light wherever it is hit.
    bool transmits = false;
    // A bump texture or an ALTITUDE brush bends its shading normal.
    bool bendsNormal = false;
};

SurfaceTraits surfaceTraits(const scene::Surface& surface);

// A group as the file stores it: its geometry with identical vertices welded (or the model's
// own when none were), and its octree.
struct Group {
    const scene::Group* model = nullptr;
    std::optional<scene::Group> welded;
    octree::Octree octree;

    const scene::Group& geometry() const { return welded ? *welded : *model; }
};

struct Scene {
    const scene::Scene* model = nullptr;
    std::vector<SurfaceTraits> surfaces; // one per model surface
    std::vector<Group> groups;           // the static group, then one per actor group
};

// The lowered program refers to the model it came from, which must outlive it.
struct Program {
    const scene::Program* model = nullptr;
    std::vector<Scene> scenes;
};

Program lower(const scene::Program& program);

// The parts, for tests and the benchmark.
std::optional<scene::Group> weldVertices(const scene::Group& group);
octree::Octree buildOctree(const scene::Group& group, const scene::Scene& scene);
Group lowerGroup(const scene::Group& group, const scene::Scene& scene);

} // namespace rs::lower
