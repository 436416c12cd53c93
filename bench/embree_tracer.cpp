#include "tracing.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <embree3/rtcore.h>
#include <string>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace rs::bench {

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

bool hitPlane(const fb::Plane& p, const RayRecord& r, float tMax, float& t) {
    float n[3] = {p.normal().x(), p.normal().y(), p.normal().z()};
    float q[3] = {p.point().x(), p.point().y(), p.point().z()};
    float denom = n[0] * r.direction[0] + n[1] * r.direction[1] + n[2] * r.direction[2];
    if (denom == 0.0f) return false;
    float num =
        n[0] * (q[0] - r.origin[0]) + n[1] * (q[1] - r.origin[1]) + n[2] * (q[2] - r.origin[2]);
    float hitT = num / denom;
    if (!(hitT > 0.0f && hitT < tMax)) return false;
    t = hitT;
    return true;
}

void memoryMonitorTotal(std::atomic<int64_t>* total, ssize_t bytes) {
    *total += bytes;
}

bool monitor(void* user, ssize_t bytes, bool) {
    memoryMonitorTotal(static_cast<std::atomic<int64_t>*>(user), bytes);
    return true;
}

} // namespace

TraceTimes traceEmbree(const fb::Scene& scene, std::span<const RayRecord> primary,
                       std::span<const RayRecord> shadow, unsigned threads, bool highQuality,
                       int passes, std::vector<HitRecord>& hits, std::vector<uint8_t>& blocked) {
    TraceTimes times;
    std::string config = "threads=" + std::to_string(threads);
    RTCDevice device = rtcNewDevice(config.c_str());
    std::atomic<int64_t> allocated{0};
    rtcSetDeviceMemoryMonitorFunction(device, monitor, &allocated);
    double start = now();
    RTCScene rtc = rtcNewScene(device);
    rtcSetSceneBuildQuality(rtc, highQuality ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
    const fb::Group& g = *scene.groups()->Get(0);
    size_t triangles = g.triangles() ? g.triangles()->size() : 0;
    size_t spheres = g.spheres() ? g.spheres()->size() : 0;
    if (triangles > 0) {
        RTCGeometry mesh = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        size_t vertices = g.vertices()->size();
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 12, vertices));
        std::memcpy(v, g.vertices()->Data(), vertices * 12);
        // The file's triangles are {v0, v1, v2, surface}: a 16-byte stride over the mapping.
        rtcSetSharedGeometryBuffer(mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   g.triangles()->Data(), 0, 16, triangles);
        rtcCommitGeometry(mesh);
        rtcAttachGeometryByID(rtc, mesh, 3);
        rtcReleaseGeometry(mesh);
    }
    if (spheres > 0) {
        RTCGeometry points = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* p = static_cast<float*>(rtcSetNewGeometryBuffer(points, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT4, 16, spheres));
        for (size_t i = 0; i < spheres; ++i) {
            const fb::Sphere* s = g.spheres()->Get(static_cast<flatbuffers::uoffset_t>(i));
            p[4 * i + 0] = s->center().x(), p[4 * i + 1] = s->center().y();
            p[4 * i + 2] = s->center().z(), p[4 * i + 3] = s->radius();
        }
        rtcCommitGeometry(points);
        rtcAttachGeometryByID(rtc, points, 2);
        rtcReleaseGeometry(points);
    }
    rtcCommitScene(rtc);
    times.build = now() - start;
    times.bytes = static_cast<uint64_t>(allocated.load()) + triangles * 12;

    std::span<const fb::Plane> planes;
    if (scene.planes() && scene.planes()->size())
        planes = {reinterpret_cast<const fb::Plane*>(scene.planes()->Data()),
                  scene.planes()->size()};
    hits.assign(primary.size(), HitRecord{});
    blocked.assign(shadow.size(), 0);
    tbb::task_arena arena(static_cast<int>(threads));
    auto tracePrimary = [&](const tbb::blocked_range<size_t>& range) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (size_t i = range.begin(); i != range.end(); ++i) {
            const RayRecord& r = primary[i];
            RTCRayHit rh;
            rh.ray.org_x = r.origin[0], rh.ray.org_y = r.origin[1], rh.ray.org_z = r.origin[2];
            rh.ray.dir_x = r.direction[0], rh.ray.dir_y = r.direction[1],
            rh.ray.dir_z = r.direction[2];
            rh.ray.tnear = 0.0f;
            rh.ray.tfar = r.tMax;
            rh.ray.time = 0.0f;
            rh.ray.mask = 0xFFFFFFFFu;
            rh.ray.id = 0;
            rh.ray.flags = 0;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(rtc, &context, &rh);
            HitRecord h;
            if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
                h = {rh.hit.geomID, rh.hit.primID, rh.ray.tfar};
            for (uint32_t k = 0; k < planes.size(); ++k) {
                float t;
                if (hitPlane(planes[k], r, h.kind ? h.t : r.tMax, t)) h = {1, k, t};
            }
            hits[i] = h;
        }
    };
    auto traceShadow = [&](const tbb::blocked_range<size_t>& range) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (size_t i = range.begin(); i != range.end(); ++i) {
            const RayRecord& r = shadow[i];
            bool occluded = false;
            for (const fb::Plane& p : planes) {
                float t;
                if (hitPlane(p, r, r.tMax, t)) occluded = true;
            }
            if (!occluded) {
                RTCRay ray;
                ray.org_x = r.origin[0], ray.org_y = r.origin[1], ray.org_z = r.origin[2];
                ray.dir_x = r.direction[0], ray.dir_y = r.direction[1], ray.dir_z = r.direction[2];
                ray.tnear = 0.0f;
                ray.tfar = r.tMax;
                ray.time = 0.0f;
                ray.mask = 0xFFFFFFFFu;
                ray.id = 0;
                ray.flags = 0;
                rtcOccluded1(rtc, &context, &ray);
                occluded = ray.tfar < 0.0f; // Embree sets tfar to -inf on a hit
            }
            blocked[i] = occluded;
        }
    };
    times.primary = times.shadow = INFINITY;
    for (int pass = 0; pass < passes; ++pass) {
        double t0 = now();
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<size_t>(0, primary.size(), 256), tracePrimary);
        });
        double t1 = now();
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<size_t>(0, shadow.size(), 256), traceShadow);
        });
        double t2 = now();
        times.primary = std::min(times.primary, t1 - t0);
        times.shadow = std::min(times.shadow, t2 - t1);
    }
    rtcReleaseScene(rtc);
    rtcReleaseDevice(device);
    return times;
}

} // namespace rs::bench
