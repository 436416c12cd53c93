#include "import/mesh_builder.h"

#include "math/tolerances.h"

#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace rs::import {

bool isDegenerate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return tolerance::degenerateTriangle(a, b, c);
}

namespace {

struct UnionFind {
    std::vector<uint32_t> parent;
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    uint32_t find(uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(uint32_t a, uint32_t b) {
        a = find(a), b = find(b);
        if (a != b) parent[b] = a;
    }
};

struct CopyKey {
    uint32_t point;
    uint32_t n[3];
    bool operator==(const CopyKey&) const = default;
};
struct CopyKeyHash {
    size_t operator()(const CopyKey& k) const {
        uint64_t h = k.point * 0x9E3779B97F4A7C15ull;
        for (uint32_t x : k.n) h = (h ^ x) * 0x100000001B3ull;
        return size_t(h ^ (h >> 29));
    }
};

CopyKey copyKey(uint32_t point, const glm::vec3& n) {
    CopyKey k{point, {}};
    std::memcpy(k.n, &n, sizeof k.n);
    return k;
}

// Each added normal is turned to the side of the running sum, as the original did, so a mesh
// whose faces disagree in winding still smooths; consistent meshes are not affected.
glm::dvec3 aligned(const glm::dvec3& n, const glm::dvec3& runningSum) {
    return glm::dot(n, runningSum) < 0 ? -n : n;
}

} // namespace

Mesh buildMesh(const MeshSource& source, SmoothingRule rule) {
    Mesh mesh;
    mesh.name = source.name;
    mesh.sourcePoints = uint32_t(source.points.size());
    mesh.vertices.reserve(source.points.size());
    for (const glm::dvec3& p : source.points) mesh.vertices.emplace_back(p);

    struct Kept {
        SourceFace face;
        glm::dvec3 normal;
    };
    std::vector<Kept> kept;
    kept.reserve(source.faces.size());
    for (const SourceFace& f : source.faces) {
        const glm::dvec3 &a = source.points[f.v[0]], &b = source.points[f.v[1]],
                         &c = source.points[f.v[2]];
        if (f.v[0] == f.v[1] || f.v[1] == f.v[2] || f.v[0] == f.v[2] || isDegenerate(a, b, c)) {
            ++mesh.degenerateDropped;
            continue;
        }
        Kept k{f, glm::normalize(glm::cross(b - a, c - a))};
        if (rule == SmoothingRule::SmoothingGroups) k.face.smooth = f.groups != 0;
        kept.push_back(k);
    }

    const size_t corners = kept.size() * 3;
    std::vector<glm::dvec3> cornerNormal(corners, glm::dvec3(0.0));
    bool anySmooth = false;
    for (const Kept& k : kept) anySmooth = anySmooth || k.face.smooth;

    if (anySmooth && rule == SmoothingRule::SharpEdges) {
        // Corners at one point join when their faces share a non-sharp edge through it; each
        // class is one smoothing fan around the point.
        struct EdgeUse {
            uint32_t face;
            uint8_t atLow, atHigh; // corner of the face at the edge's lower / higher point
        };
        std::unordered_map<uint64_t, std::vector<EdgeUse>> edges;
        edges.reserve(kept.size() * 2);
        for (uint32_t f = 0; f < kept.size(); ++f) {
            if (!kept[f].face.smooth) continue;
            const uint32_t* v = kept[f].face.v;
            for (uint8_t k = 0; k < 3; ++k) {
                uint8_t k2 = uint8_t((k + 1) % 3);
                uint64_t key = edgeKey(v[k], v[k2]);
                if (source.sharpEdges.count(key)) continue;
                bool lowFirst = v[k] < v[k2];
                edges[key].push_back({f, lowFirst ? k : k2, lowFirst ? k2 : k});
            }
        }
        UnionFind fans(corners);
        for (const auto& [key, uses] : edges) {
            for (size_t i = 1; i < uses.size(); ++i) {
                fans.unite(uses[0].face * 3 + uses[0].atLow, uses[i].face * 3 + uses[i].atLow);
                fans.unite(uses[0].face * 3 + uses[0].atHigh, uses[i].face * 3 + uses[i].atHigh);
            }
        }
        std::vector<glm::dvec3> sum(corners, glm::dvec3(0.0));
        for (uint32_t c = 0; c < corners; ++c) {
            if (!kept[c / 3].face.smooth) continue;
            uint32_t root = fans.find(c);
            sum[root] += aligned(kept[c / 3].normal, sum[root]);
        }
        for (uint32_t c = 0; c < corners; ++c)
            if (kept[c / 3].face.smooth) cornerNormal[c] = glm::normalize(sum[fans.find(c)]);
    } else if (anySmooth) {
        std::vector<uint32_t> start(source.points.size() + 1, 0);
        for (const Kept& k : kept)
            if (k.face.smooth)
                for (uint32_t v : k.face.v) ++start[v + 1];
        std::partial_sum(start.begin(), start.end(), start.begin());
        std::vector<uint32_t> incident(start.back());
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (uint32_t f = 0; f < kept.size(); ++f)
            if (kept[f].face.smooth)
                for (uint32_t v : kept[f].face.v) incident[fill[v]++] = f;
        for (uint32_t f = 0; f < kept.size(); ++f) {
            if (!kept[f].face.smooth) continue;
            for (int k = 0; k < 3; ++k) {
                uint32_t v = kept[f].face.v[k];
                glm::dvec3 sum = kept[f].normal;
                for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
                    const Kept& g = kept[incident[i]];
                    if (incident[i] != f && (g.face.groups & kept[f].face.groups))
                        sum += aligned(g.normal, sum);
                }
                cornerNormal[f * 3 + k] = glm::normalize(sum);
            }
        }
    }

    // A smooth face whose corners all carry its own normal is flat in effect; marking it flat
    // saves the renderer the interpolation.
    for (uint32_t f = 0; f < kept.size(); ++f) {
        if (!kept[f].face.smooth) continue;
        bool same = true;
        for (int k = 0; k < 3; ++k)
            same = same && glm::length(cornerNormal[f * 3 + k] - kept[f].normal) < 1e-9;
        if (same) kept[f].face.smooth = false;
    }
    anySmooth = false;
    for (const Kept& k : kept) anySmooth = anySmooth || k.face.smooth;

    std::vector<bool> assigned;
    std::vector<glm::vec3> fallback;
    if (anySmooth) {
        mesh.normals.assign(mesh.vertices.size(), glm::vec3(0.0f));
        assigned.assign(mesh.vertices.size(), false);
        fallback.assign(mesh.vertices.size(), glm::vec3(0.0f, 1.0f, 0.0f));
    }
    std::unordered_map<CopyKey, uint32_t, CopyKeyHash> copies;
    mesh.triangles.reserve(kept.size());
    for (uint32_t f = 0; f < kept.size(); ++f) {
        const SourceFace& face = kept[f].face;
        Triangle t{{face.v[0], face.v[1], face.v[2]}, face.surface, face.smooth};
        for (int k = 0; k < 3; ++k) {
            uint32_t v = face.v[k];
            if (!anySmooth) continue;
            if (!face.smooth) {
                fallback[v] = glm::vec3(kept[f].normal);
                continue;
            }
            glm::vec3 n(cornerNormal[f * 3 + k]);
            if (!assigned[v]) {
                mesh.normals[v] = n;
                assigned[v] = true;
            } else if (mesh.normals[v] != n) {
                auto [it, inserted] = copies.try_emplace(copyKey(v, n), 0u);
                if (inserted) {
                    it->second = uint32_t(mesh.vertices.size());
                    mesh.vertices.push_back(mesh.vertices[v]);
                    mesh.normals.push_back(n);
                }
                t.v[k] = it->second;
            }
        }
        mesh.triangles.push_back(t);
    }
    for (size_t v = 0; v < assigned.size(); ++v)
        if (!assigned[v]) mesh.normals[v] = fallback[v];
    return mesh;
}

uint32_t MeshAssembler::addVertex(const glm::dvec3& position, const glm::dvec3& normal) {
    positions_.push_back(position);
    mesh_.vertices.emplace_back(position);
    mesh_.normals.emplace_back(normal);
    return uint32_t(mesh_.vertices.size() - 1);
}

void MeshAssembler::addTriangle(uint32_t a, uint32_t b, uint32_t c, uint32_t surface, bool smooth) {
    if (a == b || b == c || a == c || isDegenerate(positions_[a], positions_[b], positions_[c])) {
        ++mesh_.degenerateDropped;
        return;
    }
    mesh_.triangles.push_back({{a, b, c}, surface, smooth});
    anySmooth_ = anySmooth_ || smooth;
}

Mesh MeshAssembler::finish() {
    mesh_.sourcePoints = uint32_t(mesh_.vertices.size());
    if (!anySmooth_) mesh_.normals.clear();
    return std::move(mesh_);
}

} // namespace rs::import
