// A small Imagine TDDD writer for round-trip tests, written from the layout in
// shared/data/tddd/README.md (big-endian, 16.16 FRACT, DESC ... TOBJ nesting, IFF padding).
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rs::import::test {

using Rgb = std::array<uint8_t, 3>;

struct TdddTexture {
    uint16_t flags = 0;
    glm::dvec3 pos{0.0}, axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, size{1.0};
    std::array<double, 16> params{};
    std::string name;
    bool imagine4 = false; // TXT4
};

struct TdddBrush {
    uint16_t type = 0, wrap = 0;
    glm::dvec3 pos{0.0}, axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, size{1.0};
    std::string name;
};

struct TdddObject {
    std::string name;
    std::optional<glm::dvec3> posi = glm::dvec3(0.0);
    glm::dvec3 axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    glm::dvec3 size{1.0};
    uint16_t shape = 2, lamp = 0;
    std::vector<glm::dvec3> points;
    std::vector<std::array<uint16_t, 2>> edges;
    std::vector<std::array<uint16_t, 3>> faces;
    std::optional<std::vector<uint8_t>> edgeFlags;
    Rgb colr{255, 255, 255}, refl{0, 0, 0}, tran{0, 0, 0}, spc1{255, 255, 255};
    std::vector<Rgb> clst, rlst, tlst; // written when not empty
    std::array<uint8_t, 8> prp1{255, 0, 0, 0, 0, 0, 1, 0};
    double fog = 0;
    std::vector<TdddTexture> textures;
    std::vector<TdddBrush> brushes;
    std::vector<TdddObject> children;
};

// Fills edges and faces from triangles (a, b, c) counter-clockwise seen from outside, with
// the README's rule: face = (edge a-b, edge b-c, edge c-a); edges shared.
void setTriangles(TdddObject& object, const std::vector<std::array<uint16_t, 3>>& triangles);
// The edge index joining two points (which must exist).
uint16_t edgeIndex(const TdddObject& object, uint16_t a, uint16_t b);

std::vector<uint8_t> writeTddd(const std::vector<TdddObject>& topLevel);

} // namespace rs::import::test
