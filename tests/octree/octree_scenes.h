// Scenes the octree tests build programmatically: a closed tessellated sphere, random
// triangle soups and spheres, compiled through the real scene file writer and reader.
#pragma once

#include "scene/model.h"
#include "sceneio/scene_file.h"

#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <random>
#include <stdexcept>
#include <string>

namespace rs::test {

// A scene holding `group`, with `surfaces` plain surfaces and one job, compiled to a file.
inline sceneio::SceneFile compileGroup(const scene::Group& group, uint32_t minObjects = 3,
                                       uint32_t surfaces = 1) {
    scene::Program program;
    program.source = "octree_test";
    scene::Scene s;
    s.surfaces.resize(surfaces);
    for (uint32_t i = 0; i < surfaces; ++i) s.surfaces[i].name = "s" + std::to_string(i);
    s.group = group;
    s.minObjects = minObjects;
    program.scenes.push_back(std::move(s));
    scene::Job job;
    job.right = job.width - 1;
    job.bottom = job.height - 1;
    program.jobs.push_back(job);
    auto file = sceneio::SceneFile::fromBuffer(
        sceneio::writeSceneFile(lower::lower(program), "octree_test"), "octree_test.rsb");
    if (!file) throw std::runtime_error(file.error().message);
    return std::move(*file);
}

inline const fb::Scene& sceneOf(const sceneio::SceneFile& f) {
    return *f.root().scenes()->Get(0);
}

// A closed latitude-longitude sphere with shared vertices (poles are fans).
inline scene::Group tessellatedSphere(int rings, int segments, glm::vec3 center, float radius) {
    scene::Group g;
    const double pi = 3.14159265358979323846;
    g.vertices.push_back(center + glm::vec3(0, radius, 0));
    for (int i = 1; i < rings; ++i) {
        double theta = pi * i / rings;
        for (int j = 0; j < segments; ++j) {
            double phi = 2 * pi * j / segments;
            g.vertices.push_back(center +
                                 radius * glm::vec3(float(std::sin(theta) * std::cos(phi)),
                                                    float(std::cos(theta)),
                                                    float(std::sin(theta) * std::sin(phi))));
        }
    }
    g.vertices.push_back(center - glm::vec3(0, radius, 0));
    auto at = [&](int ring, int j) { return uint32_t(1 + (ring - 1) * segments + (j % segments)); };
    uint32_t south = uint32_t(g.vertices.size() - 1);
    for (int j = 0; j < segments; ++j) {
        g.triangles.push_back({{0, at(1, j + 1), at(1, j)}, 0, false});
        for (int i = 1; i + 1 < rings; ++i) {
            g.triangles.push_back({{at(i, j), at(i, j + 1), at(i + 1, j)}, 0, false});
            g.triangles.push_back({{at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)}, 0, false});
        }
        g.triangles.push_back({{at(rings - 1, j), at(rings - 1, j + 1), south}, 0, false});
    }
    return g;
}

inline glm::vec3 randomInBox(std::mt19937& rng, glm::vec3 lo, glm::vec3 hi) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    return lo + (hi - lo) * glm::vec3(u(rng), u(rng), u(rng));
}

inline glm::vec3 randomDirection(std::mt19937& rng) {
    std::normal_distribution<float> n(0.0f, 1.0f);
    while (true) {
        glm::vec3 d(n(rng), n(rng), n(rng));
        float l = glm::length(d);
        if (l > 1e-3f) return d / l;
    }
}

// Random triangles of mixed sizes (many small, some long and thin, a few spanning the box)
// and spheres inside [-1, 1]^3, on `surfaces` surfaces.
inline scene::Group randomSoup(std::mt19937& rng, int triangles, int spheres,
                               uint32_t surfaces = 1) {
    scene::Group g;
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::uniform_int_distribution<uint32_t> surface(0, surfaces - 1);
    for (int i = 0; i < triangles; ++i) {
        float size = i % 17 == 0 ? 1.5f : i % 5 == 0 ? 0.4f : 0.08f;
        glm::vec3 c = randomInBox(rng, glm::vec3(-1), glm::vec3(1));
        uint32_t base = uint32_t(g.vertices.size());
        for (int k = 0; k < 3; ++k)
            g.vertices.push_back(c + size * (randomInBox(rng, glm::vec3(-1), glm::vec3(1))));
        g.triangles.push_back({{base, base + 1, base + 2}, surface(rng), false});
    }
    for (int i = 0; i < spheres; ++i)
        g.spheres.push_back({randomInBox(rng, glm::vec3(-1), glm::vec3(1)),
                             0.02f + 0.2f * u(rng) * u(rng), surface(rng)});
    return g;
}

} // namespace rs::test
