// rsbench: the octree benchmark (tools/bench runs it). For procedural meshes of 10k, 100k and
// 1M triangles and the SPD scenes it measures, side by side in one run and on the same rays:
// rsc's build time, rsrun's load time, primary and shadow rays per second, peak memory and
// bytes per triangle for our octree and for Embree 3, brute force as a sanity check, and
// POV-Ray 3.7 against rsrun rendering the same mesh scene. Each tracer runs in a child process
// of its own, so peak memory is that process's (wait4).
#include "child.h"
#include "compiler/compiler.h"
#include "render/camera.h"
#include "render/geometry.h"
#include "sceneio/octree_stats.h"
#include "sceneio/scene_file.h"
#include "scenes.h"
#include "tracing.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <glm/glm.hpp>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <spawn.h>
#include <sstream>
#include <string>
#include <string_view>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>
#include <vector>

namespace rs::bench {

namespace {

template <class T> void writeArray(const std::string& path, const std::vector<T>& v) {
    std::ofstream f(path, std::ios::binary);
    uint64_t n = v.size();
    f.write(reinterpret_cast<const char*>(&n), 8);
    f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(n * sizeof(T)));
}

template <class T> std::vector<T> readArray(std::ifstream& f) {
    uint64_t n = 0;
    f.read(reinterpret_cast<char*>(&n), 8);
    std::vector<T> v(n);
    f.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
    return v;
}

struct RaySet {
    std::vector<RayRecord> primary, shadow;
};

void writeRays(const std::string& path, const RaySet& rays) {
    std::ofstream f(path, std::ios::binary);
    for (const auto* v : {&rays.primary, &rays.shadow}) {
        uint64_t n = v->size();
        f.write(reinterpret_cast<const char*>(&n), 8);
        f.write(reinterpret_cast<const char*>(v->data()), std::streamsize(n * sizeof(RayRecord)));
    }
}

RaySet readRays(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    RaySet r;
    r.primary = readArray<RayRecord>(f);
    r.shadow = readArray<RayRecord>(f);
    return r;
}

render::Ray toRay(const RayRecord& r) {
    return {{r.origin[0], r.origin[1], r.origin[2]},
            {r.direction[0], r.direction[1], r.direction[2]}};
}

HitRecord toRecord(bool found, const render::Hit& h) {
    if (!found) return {};
    return {static_cast<uint32_t>(h.primitive.kind), h.primitive.index, h.t};
}

// Our tracer over the rays, `passes` times, best pass.
TraceTimes traceOurs(const fb::Scene& scene, const RaySet& rays, unsigned threads, int passes,
                     std::vector<HitRecord>& hits, std::vector<uint8_t>& blocked) {
    TraceTimes times;
    render::SceneGeometry geometry(scene);
    {
        render::TraceCounters c;
        size_t n = std::min<size_t>(rays.primary.size(), 100'000);
        for (size_t i = 0; i < n; ++i) {
            render::Hit h;
            geometry.intersect(toRay(rays.primary[i * rays.primary.size() / n]), 0.0f, INFINITY, {},
                               h, c);
        }
        std::printf("cells_per_ray %.9g\ntests_per_ray %.9g\n", double(c.nodeVisits) / n,
                    double(c.primitiveTests) / n);
    }
    hits.assign(rays.primary.size(), {});
    blocked.assign(rays.shadow.size(), 0);
    tbb::task_arena arena(static_cast<int>(threads));
    times.primary = times.shadow = INFINITY;
    for (int pass = 0; pass < passes; ++pass) {
        double t0 = now();
        arena.execute([&] {
            tbb::parallel_for(
                tbb::blocked_range<size_t>(0, rays.primary.size(), 256), [&](const auto& range) {
                    render::TraceCounters c;
                    for (size_t i = range.begin(); i != range.end(); ++i) {
                        render::Hit h;
                        bool found = geometry.intersect(toRay(rays.primary[i]), 0.0f,
                                                        rays.primary[i].tMax, {}, h, c);
                        hits[i] = toRecord(found, h);
                    }
                });
        });
        double t1 = now();
        arena.execute([&] {
            tbb::parallel_for(
                tbb::blocked_range<size_t>(0, rays.shadow.size(), 256), [&](const auto& range) {
                    render::TraceCounters c;
                    for (size_t i = range.begin(); i != range.end(); ++i)
                        blocked[i] =
                            geometry.occluded(toRay(rays.shadow[i]), 0.0f, rays.shadow[i].tMax, {},
                                              {}, c) == render::Occlusion::Blocked;
                });
        });
        double t2 = now();
        times.primary = std::min(times.primary, t1 - t0);
        times.shadow = std::min(times.shadow, t2 - t1);
    }
    return times;
}

// The child process: one tracer, one thread count; key value lines on stdout.
int child(const std::map<std::string, std::string>& a) {
    std::string tool = a.at("child");
    RaySet rays = readRays(a.at("rays"));
    if (tool == "rays-only") {
        std::vector<HitRecord> hits(rays.primary.size());
        std::vector<uint8_t> blocked(rays.shadow.size());
        std::printf("done 1\n");
        return 0;
    }
    unsigned threads = static_cast<unsigned>(std::stoul(a.at("threads")));
    int passes = std::stoi(a.at("passes"));
    double t0 = now();
    auto file = sceneio::SceneFile::open(a.at("scene"));
    double loadFirst = now() - t0;
    if (!file) {
        std::fprintf(stderr, "%s\n", file.error().message.c_str());
        return 1;
    }
    double loadBest = loadFirst;
    for (int i = 0; i < 5; ++i) {
        double s = now();
        auto again = sceneio::SceneFile::open(a.at("scene"));
        loadBest = std::min(loadBest, now() - s);
    }
    const fb::Scene& scene = *file->root().scenes()->Get(0);
    std::vector<HitRecord> hits;
    std::vector<uint8_t> blocked;
    TraceTimes t = tool == "ours" ? traceOurs(scene, rays, threads, passes, hits, blocked)
                                  : traceEmbree(scene, rays.primary, rays.shadow, threads,
                                                tool == "embree-high", passes, hits, blocked);
    if (tool == "ours") t.build = 0.0;
    std::printf(
        "load_first %.9g\nload_best %.9g\nbuild %.9g\nprimary %.9g\nshadow %.9g\nbytes %llu\n",
        loadFirst, loadBest, t.build, t.primary, t.shadow,
        static_cast<unsigned long long>(t.bytes));
    if (a.count("hits")) {
        writeArray(a.at("hits"), hits);
        writeArray(a.at("hits") + ".shadow", blocked);
    }
    return 0;
}

struct Row {
    std::string scene, tool;
    uint64_t triangles = 0, spheres = 0;
    unsigned threads = 1;
    double buildS = NAN, loadMs = NAN, primaryMrays = NAN, shadowMrays = NAN, peakMB = NAN;
    double bytesPerTriangle = NAN, primaryRatio = NAN, shadowRatio = NAN, wallS = NAN;
    std::string note;
};

struct Options {
    std::string self, out = "bench-results", csv;
    std::vector<uint32_t> sizes = {10'000, 100'000, 1'000'000};
    bool spd = true, povray = true;
    int passes = 3;
    // Each tool's child runs this many times, interleaved with the others', and the best
    // times count: a machine shared with other work slows some runs and not others.
    int rounds = 3;
    uint32_t width = 1024, height = 768;
    std::string only;
};

class Bench {
  public:
    explicit Bench(Options o) : o_(std::move(o)) {}

    int runAll() {
        mkdir(o_.out.c_str(), 0755);
        char buf[4096];
        if (!realpath(o_.out.c_str(), buf)) return 1;
        dir_ = buf;
        std::vector<BenchScene> scenes;
        for (uint32_t n : o_.sizes) scenes.push_back(torusScene(n, o_.width, o_.height));
        if (o_.spd)
            for (const char* name :
                 {"balls", "gears", "mount", "rings", "teapot", "tetra", "tree"}) {
                std::string error;
                auto s =
                    nffScene(std::string(RS_SHARED_DIR) + "/data/nff/spd/" + name + ".nff", &error);
                if (s)
                    scenes.push_back(std::move(*s));
                else
                    std::cerr << "rsbench: skipping " << name << ": " << error << "\n";
            }
        for (BenchScene& s : scenes) {
            if (!o_.only.empty() && s.name.find(o_.only) == std::string::npos) continue;
            benchScene(s);
        }
        machine_ = machineDescription();
        printTable();
        writeCsv();
        return 0;
    }

  private:
    void benchScene(BenchScene& b) {
        std::cerr << "rsbench: " << b.name << "\n";
        const scene::Group& g = b.program.scenes[0].group;
        // The build is the lowering alone (welding, octree, list width); writing is apart.
        double t0 = now();
        lower::Program lowered = lower::lower(b.program);
        double build = now() - t0;
        t0 = now();
        std::vector<uint8_t> bytes = serialize(lowered);
        double writing = now() - t0;
        std::string rsb = dir_ + "/" + b.name + ".rsb";
        {
            std::ofstream f(rsb, std::ios::binary);
            f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        }
        auto file = sceneio::SceneFile::open(rsb);
        if (!file) {
            std::cerr << "rsbench: " << file.error().message << "\n";
            return;
        }
        const fb::Scene& scene = *file->root().scenes()->Get(0);
        sceneio::OctreeStats stats = sceneio::octreeStats(file->root())[0];
        RaySet rays = makeRays(b, scene);
        std::string raysPath = dir_ + "/" + b.name + ".rays";
        writeRays(raysPath, rays);

        Row base;
        base.scene = b.name;
        base.triangles = g.triangles.size();
        base.spheres = g.spheres.size();
        std::string info = "depth " + std::to_string(stats.depth) + ", " +
                           fmt(stats.refsPerPrimitive) + " refs/prim, " +
                           std::to_string(stats.cells) + " cells, file " +
                           fmt(bytes.size() / 1e6, 1) + " MB, written in " + fmt(writing, 3) + " s";

        ChildResult baseline = run({o_.self, "--child", "rays-only", "--rays", raysPath}, dir_,
                                   dir_ + "/" + b.name + ".baseline.log");
        double baseMB = baseline.ok ? baseline.peakMB : 0.0;

        for (unsigned threads : {1u, 2u}) {
            std::map<std::string, ChildResult> results;
            std::map<std::string, std::vector<double>> primaryByRound; // NAN: the child failed
            for (int round = 0; round < o_.rounds; ++round) {
                for (const char* tool : {"ours", "embree", "embree-high"}) {
                    std::string hits = dir_ + "/" + b.name + "." + tool + ".hits";
                    std::vector<std::string> args = {o_.self,
                                                     "--child",
                                                     tool,
                                                     "--scene",
                                                     rsb,
                                                     "--rays",
                                                     raysPath,
                                                     "--threads",
                                                     std::to_string(threads),
                                                     "--passes",
                                                     std::to_string(o_.passes)};
                    if (threads == 1 && round == 0) args.insert(args.end(), {"--hits", hits});
                    ChildResult r = run(args, dir_, dir_ + "/" + b.name + "." + tool + ".log");
                    if (!r.ok) std::cerr << "rsbench: " << tool << " failed:\n" << r.output << "\n";
                    primaryByRound[tool].push_back(
                        r.ok && r.values.count("primary") ? r.values.at("primary") : NAN);
                    if (round == 0 || !results[tool].ok) {
                        results[tool] = r;
                    } else if (r.ok) {
                        for (const char* key : {"primary", "shadow", "load_first", "load_best"})
                            if (r.values.count(key))
                                results[tool].values[key] =
                                    std::min(results[tool].values[key], r.values.at(key));
                    }
                }
            }
            const ChildResult& ours = results["ours"];
            for (const char* tool : {"ours", "embree", "embree-high"}) {
                const ChildResult& r = results[tool];
                if (!r.ok) continue;
                Row row = base;
                row.tool = tool == std::string("ours") ? "octree" : tool;
                row.threads = threads;
                row.primaryMrays = rays.primary.size() / r.values.at("primary") / 1e6;
                row.shadowMrays = rays.shadow.size() / r.values.at("shadow") / 1e6;
                row.peakMB = r.peakMB - baseMB;
                if (row.tool == "octree") {
                    row.buildS = build;
                    row.loadMs = r.values.at("load_first") * 1e3;
                    row.bytesPerTriangle = base.triangles ? stats.bytesPerTriangle : NAN;
                    row.note =
                        info + ", load best " + fmt(r.values.at("load_best") * 1e3) + " ms, " +
                        fmt(r.values.count("cells_per_ray") ? r.values.at("cells_per_ray") : NAN,
                            1) +
                        " cells and " +
                        fmt(r.values.count("tests_per_ray") ? r.values.at("tests_per_ray") : NAN,
                            1) +
                        " tests per primary ray";
                } else {
                    row.buildS = r.values.at("build");
                    row.bytesPerTriangle =
                        base.triangles ? r.values.at("bytes") / base.triangles : NAN;
                    if (ours.ok) {
                        row.primaryRatio = ours.values.at("primary") > 0
                                               ? r.values.at("primary") / ours.values.at("primary")
                                               : NAN;
                        row.shadowRatio = r.values.at("shadow") / ours.values.at("shadow");
                    }
                    if (threads == 1) row.note = compareHits(b.name, tool);
                    std::string spread = roundRatios(primaryByRound[tool], primaryByRound["ours"]);
                    if (!spread.empty()) row.note += (row.note.empty() ? "" : "; ") + spread;
                }
                rows_.push_back(row);
            }
        }
        if (base.triangles <= 20'000) bruteForce(b, scene, rays);
        if (o_.povray && b.name.rfind("torus", 0) == 0) povray(b, rsb, base);
    }

    // Primary rays from the job's camera through every pixel; a shadow ray towards the light
    // from each primary hit, leaving the surface as rsrun does.
    RaySet makeRays(const BenchScene& b, const fb::Scene& scene) {
        const scene::Job& j = b.program.jobs[0];
        render::Camera camera(glm::dvec3(j.camera.position), glm::dvec3(j.camera.viewpoint),
                              glm::dvec3(j.camera.viewup), j.camera.fovX, j.camera.fovY, j.width,
                              j.height);
        RaySet rays;
        rays.primary.resize(size_t{j.width} * j.height);
        for (uint32_t y = 0; y < j.height; ++y)
            for (uint32_t x = 0; x < j.width; ++x) {
                render::Ray r = camera.pixelRay(x, y);
                rays.primary[size_t{y} * j.width + x] = {
                    {r.origin.x, r.origin.y, r.origin.z},
                    {r.direction.x, r.direction.y, r.direction.z},
                    INFINITY};
            }
        render::SceneGeometry geometry(scene);
        std::vector<RayRecord> shadow(rays.primary.size());
        std::vector<uint8_t> has(rays.primary.size(), 0);
        tbb::parallel_for(
            tbb::blocked_range<size_t>(0, rays.primary.size()), [&](const auto& range) {
                render::TraceCounters c;
                for (size_t i = range.begin(); i != range.end(); ++i) {
                    render::Ray r = toRay(rays.primary[i]);
                    render::Hit h;
                    if (!geometry.intersect(r, 0.0f, INFINITY, {}, h, c)) continue;
                    render::SurfacePoint sp = geometry.surfacePoint(r, h);
                    glm::vec3 toLight = b.light - sp.position;
                    glm::vec3 side = glm::dot(toLight, sp.geometricNormal) >= 0
                                         ? sp.geometricNormal
                                         : -sp.geometricNormal;
                    glm::vec3 o =
                        sp.position + render::offsetDistance(r.origin, h.t, sp.position) * side;
                    glm::vec3 d = b.light - o;
                    float dist = glm::length(d);
                    if (!(dist > 0)) continue;
                    d /= dist;
                    shadow[i] = {{o.x, o.y, o.z}, {d.x, d.y, d.z}, dist};
                    has[i] = 1;
                }
            });
        for (size_t i = 0; i < shadow.size(); ++i)
            if (has[i]) rays.shadow.push_back(shadow[i]);
        return rays;
    }

    // Each round's primary-ray ratio, the tool's time over ours from the same round (the two
    // children ran one after the other), as "per round a–b": how far the machine's drift
    // moves the ratio that the best passes give.
    static std::string roundRatios(const std::vector<double>& tool,
                                   const std::vector<double>& ours) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < tool.size() && i < ours.size(); ++i) {
            double ratio = tool[i] / ours[i];
            if (!std::isfinite(ratio)) continue;
            lo = std::min(lo, ratio);
            hi = std::max(hi, ratio);
        }
        if (lo > hi) return "";
        return "primary ratio per round " + fmt(lo) + "-" + fmt(hi);
    }

    std::string compareHits(const std::string& name, const std::string& tool) {
        std::ifstream a(dir_ + "/" + name + ".ours.hits", std::ios::binary),
            b(dir_ + "/" + name + "." + tool + ".hits", std::ios::binary);
        auto ours = readArray<HitRecord>(a);
        auto theirs = readArray<HitRecord>(b);
        std::ifstream as(dir_ + "/" + name + ".ours.hits.shadow", std::ios::binary),
            bs(dir_ + "/" + name + "." + tool + ".hits.shadow", std::ios::binary);
        auto oursS = readArray<uint8_t>(as);
        auto theirsS = readArray<uint8_t>(bs);
        size_t differ = 0, ties = 0, shadowDiffer = 0;
        for (size_t i = 0; i < std::min(ours.size(), theirs.size()); ++i) {
            const HitRecord &x = ours[i], &y = theirs[i];
            if (x.kind == y.kind && x.index == y.index) continue;
            if (x.kind && y.kind && std::abs(x.t - y.t) <= 1e-4f * std::max(x.t, y.t))
                ++ties;
            else
                ++differ;
        }
        for (size_t i = 0; i < std::min(oursS.size(), theirsS.size()); ++i)
            shadowDiffer += oursS[i] != theirsS[i];
        return "vs octree: " + std::to_string(differ) + " primary differ, " + std::to_string(ties) +
               " ties, " + std::to_string(shadowDiffer) + " shadow differ";
    }

    void bruteForce(const BenchScene& b, const fb::Scene& scene, const RaySet& rays) {
        render::SceneGeometry octree(scene), brute(scene, {.octree = false});
        size_t n = std::min<size_t>(rays.primary.size(), 20'000), differ = 0;
        render::TraceCounters c;
        double t0 = now();
        std::vector<HitRecord> bf(n);
        for (size_t i = 0; i < n; ++i) {
            render::Hit h;
            bool f = brute.intersect(toRay(rays.primary[i * rays.primary.size() / n]), 0.0f,
                                     INFINITY, {}, h, c);
            bf[i] = toRecord(f, h);
        }
        double seconds = now() - t0;
        for (size_t i = 0; i < n; ++i) {
            render::Hit h;
            bool f = octree.intersect(toRay(rays.primary[i * rays.primary.size() / n]), 0.0f,
                                      INFINITY, {}, h, c);
            HitRecord o = toRecord(f, h);
            if (o.kind != bf[i].kind || o.index != bf[i].index || o.t != bf[i].t) ++differ;
        }
        Row row;
        row.scene = b.name;
        row.tool = "brute force";
        row.triangles = b.program.scenes[0].group.triangles.size();
        row.spheres = b.program.scenes[0].group.spheres.size();
        row.primaryMrays = n / seconds / 1e6;
        row.note =
            std::to_string(n) + " rays, " + std::to_string(differ) + " differ from the octree";
        rows_.push_back(row);
    }

    void povray(const BenchScene& b, const std::string& rsb, const Row& base) {
        std::string pov = dir_ + "/" + b.name + ".pov";
        {
            std::ofstream f(pov);
            f << povrayScene(b);
        }
        const scene::Job& j = b.program.jobs[0];
        for (unsigned threads : {1u, 2u}) {
            ChildResult ours = run({RS_RSRUN_PATH, rsb, "--job", "0", "-o", b.name + ".rsrun.png",
                                    "--threads", std::to_string(threads), "-q"},
                                   dir_, dir_ + "/" + b.name + ".rsrun.log");
            ChildResult pr = run({"povray", "+I" + pov, "+O" + b.name + ".povray.png",
                                  "+W" + std::to_string(j.width), "+H" + std::to_string(j.height),
                                  "-D", "-A", "+FN", "+WT" + std::to_string(threads)},
                                 dir_, dir_ + "/" + b.name + ".povray.log");
            Row r = base;
            r.tool = "rsrun";
            r.threads = threads;
            r.wallS = ours.wall;
            r.peakMB = ours.peakMB;
            r.note = ours.ok ? "full render: primary + shadow rays, shading, PNG" : "rsrun failed";
            rows_.push_back(r);
            Row p = base;
            p.tool = "povray";
            p.threads = threads;
            p.wallS = pr.wall;
            p.peakMB = pr.peakMB;
            p.primaryRatio = pr.wall / ours.wall;
            p.note = pr.ok ? "parse " + fmt(povTime(pr.output, "Parse Time"), 2) + " s, bounding " +
                                 fmt(povTime(pr.output, "Bounding Time"), 2) + " s, render " +
                                 fmt(povTime(pr.output, "Render Time"), 2) + " s"
                           : "povray failed (see " + b.name + ".povray.log)";
            rows_.push_back(p);
        }
    }

    void printTable() {
        std::printf("\nmachine: %s\n", machine_.c_str());
        std::printf("\n%-14s %9s %-12s %2s %8s %8s %9s %9s %8s %7s %7s %7s %8s  %s\n", "scene",
                    "triangles", "tool", "th", "build s", "load ms", "prim Mr/s", "shad Mr/s",
                    "peak MB", "B/tri", "prim x", "shad x", "wall s", "notes");
        for (const Row& r : rows_)
            std::printf("%-14s %9llu %-12s %2u %8s %8s %9s %9s %8s %7s %7s %7s %8s  %s\n",
                        r.scene.c_str(), static_cast<unsigned long long>(r.triangles),
                        r.tool.c_str(), r.threads, fmt(r.buildS, 3).c_str(),
                        fmt(r.loadMs, 2).c_str(), fmt(r.primaryMrays).c_str(),
                        fmt(r.shadowMrays).c_str(), fmt(r.peakMB, 1).c_str(),
                        fmt(r.bytesPerTriangle, 1).c_str(), fmt(r.primaryRatio).c_str(),
                        fmt(r.shadowRatio).c_str(), fmt(r.wallS, 2).c_str(), r.note.c_str());
        std::printf("\nprim x / shad x: Embree's time over the octree's for the same rays (above "
                    "1: the octree "
                    "is faster); for povray: its wall time over rsrun's.\n");
    }

    void writeCsv() {
        std::string path = o_.csv.empty() ? dir_ + "/bench.csv" : o_.csv;
        std::ofstream f(path);
        f << "scene,triangles,spheres,tool,threads,build_s,load_ms,primary_mrays,shadow_mrays,peak_"
             "mb,"
             "bytes_per_triangle,primary_ratio,shadow_ratio,wall_s,notes\n";
        for (const Row& r : rows_)
            f << r.scene << ',' << r.triangles << ',' << r.spheres << ',' << r.tool << ','
              << r.threads << ',' << fmt(r.buildS, 4) << ',' << fmt(r.loadMs, 3) << ','
              << fmt(r.primaryMrays, 3) << ',' << fmt(r.shadowMrays, 3) << ',' << fmt(r.peakMB, 1)
              << ',' << fmt(r.bytesPerTriangle, 2) << ',' << fmt(r.primaryRatio, 3) << ','
              << fmt(r.shadowRatio, 3) << ',' << fmt(r.wallS, 3) << ",\"" << r.note << "\"\n";
        std::ofstream(dir_ + "/machine.txt") << machine_ << "\n";
        std::cerr << "rsbench: wrote " << path << " and " << dir_ << "/machine.txt\n";
    }

    Options o_;
    std::string dir_;
    std::string machine_; // machineDescription(), read once
    std::vector<Row> rows_;
};

} // namespace

} // namespace rs::bench

namespace {

constexpr const char* kUsage =
    "usage: rsbench [--out DIR] [--csv FILE] [--sizes N,N,...] [--spd 0|1] [--povray 0|1]\n"
    "               [--passes N] [--rounds N] [--width W] [--height H] [--only NAME]\n"
    "Every option takes a value; docs/performance.md says what each one does.\n";

} // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::string_view(argv[i]) == "--help" || std::string_view(argv[i]) == "-h") {
            std::cout << kUsage;
            return 0;
        }
    std::map<std::string, std::string> a;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string k = argv[i];
        if (k.rfind("--", 0) != 0) {
            std::cerr << kUsage;
            return 2;
        }
        a[k.substr(2)] = argv[i + 1];
    }
    if (argc % 2 == 0) {
        std::cerr << "rsbench: every option takes a value\n" << kUsage;
        return 2;
    }
    if (a.count("child")) return rs::bench::child(a);
    for (const auto& [key, value] : a) {
        static const std::set<std::string> known = {"out",    "csv",    "sizes", "spd",    "povray",
                                                    "passes", "rounds", "width", "height", "only"};
        if (!known.count(key)) {
            std::cerr << "rsbench: unknown option --" << key << "\n" << kUsage;
            return 2;
        }
    }
    rs::bench::Options o;
    char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) return 1;
    self[n] = 0;
    o.self = self;
    if (a.count("out")) o.out = a["out"];
    if (a.count("csv")) o.csv = a["csv"];
    if (a.count("sizes")) {
        o.sizes.clear();
        std::stringstream s(a["sizes"]);
        std::string item;
        while (std::getline(s, item, ',')) {
            if (item.empty()) continue;
            std::optional<uint32_t> size =
                rs::bench::wholeNumber("rsbench", "sizes", item, 100'000'000);
            if (!size) return 2;
            o.sizes.push_back(*size);
        }
    }
    for (const char* flag : {"spd", "povray"})
        if (a.count(flag) && a[flag] != "0" && a[flag] != "1") {
            std::cerr << "rsbench: --" << flag << " takes 0 or 1, not '" << a[flag] << "'\n";
            return 2;
        }
    if (a.count("spd")) o.spd = a["spd"] == "1";
    if (a.count("povray")) o.povray = a["povray"] == "1";
    for (auto [key, field] : {std::pair{"passes", &o.passes}, std::pair{"rounds", &o.rounds}})
        if (a.count(key)) {
            std::optional<uint32_t> v = rs::bench::wholeNumber("rsbench", key, a[key], 1000);
            if (!v) return 2;
            *field = static_cast<int>(*v);
        }
    for (auto [key, field] : {std::pair{"width", &o.width}, std::pair{"height", &o.height}})
        if (a.count(key)) {
            std::optional<uint32_t> v = rs::bench::wholeNumber("rsbench", key, a[key], 16384);
            if (!v) return 2;
            *field = *v;
        }
    if (a.count("only")) o.only = a["only"];
    return rs::bench::Bench(o).runAll();
}
