#include "import/triangulate.h"

#include <cmath>

namespace rs::import {

glm::dvec3 polygonNormal(const std::vector<glm::dvec3>& points) {
    glm::dvec3 n(0.0);
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::dvec3& a = points[i];
        const glm::dvec3& b = points[(i + 1) % points.size()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

namespace {

double cross2(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool inTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b,
                const glm::dvec2& c) {
    return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

} // namespace

std::vector<std::array<uint32_t, 3>> triangulate(const std::vector<glm::dvec3>& points,
                                                 const glm::dvec3& normal, bool* fanned) {
    const size_t n = points.size();
    std::vector<std::array<uint32_t, 3>> out;
    if (fanned) *fanned = false;
    if (n < 3) return out;
    out.reserve(n - 2);
    auto fan = [&] {
        for (uint32_t i = 1; i + 1 < n; ++i) out.push_back({0, i, i + 1});
        return out;
    };
    glm::dvec3 an = glm::abs(normal);
    if (an.x == 0 && an.y == 0 && an.z == 0) return fan();

    // Project along the dominant axis, keeping the turning sense (counter-clockwise in 2D).
    int drop = an.x >= an.y && an.x >= an.z ? 0 : an.y >= an.z ? 1 : 2;
    int u = (drop + 1) % 3, v = (drop + 2) % 3;
    if (normal[drop] < 0) std::swap(u, v);
    std::vector<glm::dvec2> p(n);
    for (size_t i = 0; i < n; ++i) p[i] = {points[i][u], points[i][v]};

    bool convex = true;
    for (size_t i = 0; i < n && convex; ++i)
        convex = cross2(p[i], p[(i + 1) % n], p[(i + 2) % n]) >= 0;
    if (convex) return fan();
    if (n > kMaxEarClipPoints) {
        if (fanned) *fanned = true;
        return fan();
    }

    std::vector<uint32_t> ring(n);
    for (uint32_t i = 0; i < n; ++i) ring[i] = i;
    size_t i = 0;
    size_t failures = 0;
    while (ring.size() > 3) {
        const size_t m = ring.size();
        i %= m;
        uint32_t a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
        bool ear = cross2(p[a], p[b], p[c]) > 0;
        for (size_t k = 0; ear && k < m; ++k) {
            uint32_t q = ring[k];
            if (q == a || q == b || q == c) continue;
            if (p[q] == p[a] || p[q] == p[b] || p[q] == p[c]) continue;
            if (inTriangle(p[q], p[a], p[b], p[c])) ear = false;
        }
        if (ear || failures >= m) {
            // After a full round without an ear the polygon is not simple; cutting anyway keeps
            // the count at n − 2 and ends the loop.
            out.push_back({a, b, c});
            ring.erase(ring.begin() + std::ptrdiff_t(i));
            failures = 0;
            if (i > 0) --i;
        } else {
            ++i;
            ++failures;
        }
    }
    out.push_back({ring[0], ring[1], ring[2]});
    return out;
}

} // namespace rs::import
