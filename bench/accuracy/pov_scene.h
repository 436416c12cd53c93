// bench/accuracy: one job of a compiled scene as a POV-Ray 3.7 scene, so that POV-Ray's own
// adaptive antialiasing, area lights and focal blur can be charted on the same geometry. The
// translation keeps the geometry, camera, lights and the surface attributes POV-Ray has words
// for; what it cannot say (RayStorm textures, brushes, backdrops, actors) is listed, never
// silently dropped.
#pragma once

#include "base/expected.h"
#include "schema/scene_generated.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rs::bench {

struct PovSampling {
    uint32_t areaSide = 1;    // area_light grid per axis for lights with SIZE (1 = point)
    bool adaptiveArea = true; // `adaptive 1` (measured runs) or the full jittered grid (reference)
    uint32_t blurSamples = 0; // focal_blur samples when the camera has an aperture (0 = no blur)
};

struct PovScene {
    std::string text;
    std::vector<std::string> approximations; // what the translation left out or approximated
};

// Fails for scenes whose job moves things (actors): POV-Ray would need one scene per time.
Expected<PovScene> povScene(const fb::SceneFile& file, uint32_t job, const PovSampling& sampling);

} // namespace rs::bench
