// render: RayStorm's pinhole camera (docs/shading.md, "Camera"). Left-handed: with the eye at
// (0,0,-10) looking at the origin and up +y, world +x is on the right of the picture and +y at the
// top. A pixel is sampled at its integer coordinate, so the optical axis passes through pixel
// (xres/2, yres/2) counted from the bottom-left.
#pragma once

#include "render/geometry.h"

#include <cstdint>
#include <glm/vec3.hpp>

namespace rs::render {

class Camera {
  public:
    Camera(const glm::dvec3& eye, const glm::dvec3& lookpoint, const glm::dvec3& up, double fovX,
           double fovY, uint32_t width, uint32_t height);

    // The ray through camera coordinate (x, y): x to the right, y upwards from the bottom row.
    Ray ray(double x, double y) const;
    // The same ray from a point of a square lens (docs/sampling.md, "Depth of field"): the eye
    // moves by aperture·(a·I + b·J) with (a, b) in [−1, 1]², and the ray still meets the unit ray
    // at `focalDistance`, so points on that sphere around the eye stay sharp.
    Ray lensRay(double x, double y, double a, double b, double aperture,
                double focalDistance) const;
    // The same for output pixel (column, row), row 0 at the top.
    Ray pixelRay(uint32_t column, uint32_t row) const {
        return ray(column, static_cast<double>(height_) - 1.0 - row);
    }

  private:
    glm::dvec3 eye_;
    glm::dvec3 corner_, stepX_, stepY_;
    glm::dvec3 frameI_, frameJ_; // unit: I to the picture's left, J up
    uint32_t height_;
};

} // namespace rs::render
