// The camera of docs/shading.md, "Camera", rederived for tests independently of the renderer: the
// ray through a pixel, and where a point lands in the picture.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

namespace rs::test {

struct SpecCamera {
    glm::dvec3 eye, dir, forward, corner, sx, sy;
    double length;
    uint32_t width, height;

    SpecCamera(glm::dvec3 pos, glm::dvec3 look, glm::dvec3 up, double fx, double fy, uint32_t w,
               uint32_t h)
        : eye(pos), dir(look - pos), width(w), height(h) {
        length = glm::length(dir);
        forward = dir / length;
        glm::dvec3 i = glm::normalize(glm::cross(forward, up));
        glm::dvec3 j = glm::normalize(glm::cross(i, forward));
        sx = -(2 * length * std::tan(glm::radians(fx) / 2) / w) * i;
        sy = (2 * length * std::tan(glm::radians(fy) / 2) / h) * j;
        corner = dir - 0.5 * w * sx - 0.5 * h * sy;
    }

    // The unit ray direction through a pixel (row 0 at the top).
    glm::dvec3 direction(uint32_t column, uint32_t row) const {
        double y = double(height) - 1 - row;
        return glm::normalize(corner + double(column) * sx + y * sy);
    }

    // Camera coordinates of a point in front of the eye: x right, y up from the bottom.
    glm::dvec2 project(glm::dvec3 p) const {
        glm::dvec3 v = p - eye;
        double scale = length / glm::dot(v, forward); // v·scale = dir + a·sx + b·sy
        return {width / 2.0 + glm::dot(v * scale, sx) / glm::dot(sx, sx),
                height / 2.0 + glm::dot(v * scale, sy) / glm::dot(sy, sy)};
    }
};

} // namespace rs::test
