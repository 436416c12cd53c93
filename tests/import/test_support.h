// Shared helpers for the importer tests: data files are read in place from RS_SHARED_DIR.
#pragma once

#include "import/import.h"
#include "prerequisites.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

namespace rs::import::test {

inline std::string sharedPath(const std::string& relative) {
    return std::string(RS_SHARED_DIR) + "/" + relative;
}

inline std::optional<std::vector<uint8_t>> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// Reads a shared data file or skips the test with a message saying which file is missing.
#define RS_READ_SHARED_OR_SKIP(var, relative)                                                      \
    auto var##_opt = ::rs::import::test::readBytes(::rs::import::test::sharedPath(relative));      \
    if (!var##_opt)                                                                                \
        RS_SKIP_MISSING("shared test data missing: " << ::rs::import::test::sharedPath(relative)); \
    const std::vector<uint8_t>& var = *var##_opt

inline Expected<ImportedObject> importBytes(const std::vector<uint8_t>& bytes,
                                            const std::string& name,
                                            const Placement& placement = {}) {
    return importObject(std::span<const uint8_t>(bytes.data(), bytes.size()), name, placement);
}

struct Box {
    glm::vec3 lo{1e30f}, hi{-1e30f};
    void add(const glm::vec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
};

inline glm::dvec3 faceNormal(const Mesh& m, const Triangle& t) {
    glm::dvec3 a(m.vertices[t.v[0]]), b(m.vertices[t.v[1]]), c(m.vertices[t.v[2]]);
    return glm::cross(b - a, c - a);
}

inline glm::dvec3 faceCentroid(const Mesh& m, const Triangle& t) {
    return (glm::dvec3(m.vertices[t.v[0]]) + glm::dvec3(m.vertices[t.v[1]]) +
            glm::dvec3(m.vertices[t.v[2]])) /
           3.0;
}

} // namespace rs::import::test
