#include "math/keyframes.h"

#include "math/align.h"

namespace rs {

namespace {

// The key that governs time t and the value it starts from (docs/animation.md, "Tracks").
struct Segment {
    const Key* key = nullptr;
    const Key* previous = nullptr; // the latest key that ended at or before t
};

// Latest end at or before `t`; among equal ends the most recently added.
const Key* latestEnded(std::span<const Key> track, double t, const Key* except = nullptr) {
    const Key* best = nullptr;
    for (const Key& k : track)
        if (&k != except && k.to <= t && (!best || k.to >= best->to)) best = &k;
    return best;
}

Segment segmentAt(std::span<const Key> track, double t) {
    Segment s;
    for (const Key& k : track)
        if (k.from <= t && t <= k.to) s.key = &k; // later keys win
    if (!s.key) s.key = latestEnded(track, t);
    if (s.key && t < s.key->to) s.previous = latestEnded(track, t);
    return s;
}

glm::dvec3 valueAt(std::span<const Key> track, double t, int depth);

// The slope of a spline track where the segment `key` (starting from `startValue` at
// key.from) meets what comes next: Catmull-Rom when another key continues the motion at
// key.to, zero when the track holds still there.
glm::dvec3 endSlope(std::span<const Key> track, const Key& key, const glm::dvec3& startValue) {
    const Key* next = nullptr;
    for (const Key& k : track)
        if (&k != &key && k.from == key.to && k.to > k.from) next = &k;
    if (!next) return glm::dvec3(0.0);
    return (next->value - startValue) / (next->to - key.from);
}

glm::dvec3 startSlope(std::span<const Key> track, const Key& key, const glm::dvec3& startValue,
                      int depth) {
    // The segment that ends where this one begins, if the motion runs on without a hold.
    const Key* before = nullptr;
    for (const Key& k : track)
        if (&k != &key && k.to == key.from && k.to > k.from) before = &k;
    if (!before) return glm::dvec3(0.0);
    glm::dvec3 beforeStart = depth > 0 ? valueAt(track, before->from, depth - 1) : startValue;
    return (key.value - beforeStart) / (key.to - before->from);
}

glm::dvec3 valueAt(std::span<const Key> track, double t, int depth) {
    Segment s = segmentAt(track, t);
    if (!s.key) return glm::dvec3(0.0);
    if (!s.previous || !(t < s.key->to)) return s.key->value;
    const Key& k = *s.key;
    glm::dvec3 a = s.previous->value, b = k.value;
    double length = k.to - k.from;
    double u = (t - k.from) / length;
    if (!k.spline) return a + u * (b - a);
    glm::dvec3 m0 = startSlope(track, k, a, depth) * length, m1 = endSlope(track, k, a) * length;
    double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * a + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * b +
           (u3 - u2) * m1;
}

} // namespace

glm::dvec3 trackValue(std::span<const Key> track, double t) {
    // Slopes look one segment back for its start value; a chain of segments needs no more.
    return valueAt(track, t, 1);
}

ActorMotion actorMotion(std::span<const Key> position, std::span<const Key> alignment,
                        std::span<const Key> size, double t) {
    glm::dvec3 p0 = trackValue(position, 0.0), p1 = trackValue(position, t);
    glm::dvec3 a0 = trackValue(alignment, 0.0), a1 = trackValue(alignment, t);
    glm::dvec3 s0 = trackValue(size, 0.0), s1 = trackValue(size, t);
    ActorMotion m;
    m.scale = glm::dvec3(s0.x != 0 ? s1.x / s0.x : 1.0, s0.y != 0 ? s1.y / s0.y : 1.0,
                         s0.z != 0 ? s1.z / s0.z : 1.0);
    m.rotation = alignRotation(a1 - a0);
    glm::dmat3 scale(1.0);
    scale[0][0] = m.scale.x, scale[1][1] = m.scale.y, scale[2][2] = m.scale.z;
    m.linear = m.rotation * scale;
    m.translation = p1 - m.linear * p0;
    return m;
}

} // namespace rs
