#include "render/camera.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace rs::render {

Camera::Camera(const glm::dvec3& eye, const glm::dvec3& lookpoint, const glm::dvec3& up,
               double fovX, double fovY, uint32_t width, uint32_t height)
    : eye_(eye), height_(height) {
    glm::dvec3 dir = lookpoint - eye;
    double length = glm::length(dir);
    glm::dvec3 d = dir / length;
    glm::dvec3 i = glm::normalize(glm::cross(d, up)); // points to the picture's left
    glm::dvec3 j = glm::normalize(glm::cross(i, d));
    stepX_ = -(2.0 * length * std::tan(glm::radians(fovX) / 2.0) / width) * i;
    stepY_ = (2.0 * length * std::tan(glm::radians(fovY) / 2.0) / height) * j;
    corner_ = dir - 0.5 * width * stepX_ - 0.5 * height * stepY_;
    frameI_ = i;
    frameJ_ = j;
}

Ray Camera::lensRay(double x, double y, double a, double b, double aperture,
                    double focalDistance) const {
    glm::dvec3 d = glm::normalize(corner_ + x * stepX_ + y * stepY_);
    glm::dvec3 offset = aperture * (a * frameI_ + b * frameJ_);
    glm::dvec3 dir = glm::normalize(focalDistance * d - offset);
    return Ray{glm::vec3(eye_ + offset), glm::vec3(dir)};
}

Ray Camera::ray(double x, double y) const {
    glm::dvec3 d = glm::normalize(corner_ + x * stepX_ + y * stepY_);
    return Ray{glm::vec3(eye_), glm::vec3(d)};
}

} // namespace rs::render
