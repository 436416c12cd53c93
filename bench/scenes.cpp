#include "scenes.h"

#include "import/import.h"

#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>

namespace rs::bench {

namespace {

constexpr double kPi = 3.14159265358979323846;

scene::Job jobFor(uint32_t width, uint32_t height, const scene::Camera& camera) {
    scene::Job job;
    job.width = width;
    job.height = height;
    job.camera = camera;
    job.right = width - 1;
    job.bottom = height - 1;
    job.outputs.push_back({"rsrun.png", ImageFormat::Png});
    return job;
}

// Square pixels: the vertical field of view that goes with a horizontal one.
float fovYFor(float fovX, uint32_t width, uint32_t height) {
    double t = std::tan(glm::radians(double(fovX)) / 2) * height / width;
    return static_cast<float>(glm::degrees(2 * std::atan(t)));
}

} // namespace

BenchScene torusScene(uint32_t triangles, uint32_t width, uint32_t height) {
    BenchScene b;
    uint32_t minor = std::max<uint32_t>(3, uint32_t(std::lround(std::sqrt(triangles / 4.0))));
    uint32_t major = 2 * minor;
    b.name = "torus-" + std::to_string(2 * major * minor);
    scene::Scene s;
    s.surfaces.push_back(scene::Surface{});
    s.surfaces[0].name = "grey";
    s.surfaces[0].diffuse = glm::vec3(0.8f);
    s.surfaces[0].specular = glm::vec3(0.5f);
    scene::Group& g = s.group;
    g.vertices.reserve(size_t{major} * minor);
    for (uint32_t i = 0; i < major; ++i) {
        double u = 2 * kPi * i / major;
        for (uint32_t j = 0; j < minor; ++j) {
            double v = 2 * kPi * j / minor;
            double r = 0.35 * (1 + 0.12 * std::sin(9 * u) * std::sin(7 * v) +
                               0.05 * std::sin(31 * u + 3 * v));
            double ring = 1.0 + r * std::cos(v);
            g.vertices.emplace_back(float(ring * std::cos(u)), float(r * std::sin(v)),
                                    float(ring * std::sin(u)));
        }
    }
    auto at = [&](uint32_t i, uint32_t j) { return (i % major) * minor + (j % minor); };
    g.triangles.reserve(size_t{2} * major * minor);
    for (uint32_t i = 0; i < major; ++i)
        for (uint32_t j = 0; j < minor; ++j) {
            g.triangles.push_back({{at(i, j), at(i + 1, j), at(i, j + 1)}, 0, false});
            g.triangles.push_back({{at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, 0, false});
        }
    scene::Light light;
    light.position = glm::vec3(2.0f, 4.0f, -3.0f);
    light.shadow = true;
    s.lights.push_back(light);
    b.light = light.position;
    scene::Camera camera;
    camera.position = glm::vec3(0.0f, 1.7f, -2.6f);
    camera.viewpoint = glm::vec3(0.0f, -0.15f, 0.0f);
    camera.viewup = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.fovX = 58.0f;
    camera.fovY = fovYFor(camera.fovX, width, height);
    b.program.source = b.name;
    b.program.scenes.push_back(std::move(s));
    b.program.jobs.push_back(jobFor(width, height, camera));
    return b;
}

std::optional<BenchScene> nffScene(const std::string& path, std::string* error) {
    auto imported = import::importObjectFile(path, import::Placement{});
    if (!imported) {
        if (error) *error = imported.error().message;
        return std::nullopt;
    }
    BenchScene b;
    std::string file = path.substr(path.find_last_of('/') + 1);
    b.name = "spd-" + file.substr(0, file.find('.'));
    scene::Scene s;
    for (const import::Surface& is : imported->surfaces) {
        scene::Surface sf;
        sf.name = is.name;
        const import::SurfaceAttributes& a = is.attributes;
        sf.ambient = a.ambient, sf.diffuse = a.diffuse, sf.specular = a.specular;
        sf.difftrans = a.difftrans, sf.spectrans = a.spectrans, sf.reflect = a.reflect;
        sf.transpar = a.transpar, sf.refexp = a.refexp, sf.transexp = a.transexp;
        sf.transluc = a.transluc, sf.refrindex = a.refrindex, sf.foglen = a.foglen;
        sf.bright = a.bright;
        s.surfaces.push_back(sf);
    }
    if (s.surfaces.empty()) s.surfaces.emplace_back();
    scene::Group& g = s.group;
    for (const import::Mesh& m : imported->meshes) {
        uint32_t base = static_cast<uint32_t>(g.vertices.size());
        g.vertices.insert(g.vertices.end(), m.vertices.begin(), m.vertices.end());
        if (m.normals.empty())
            g.normals.resize(g.vertices.size(), glm::vec3(0.0f));
        else
            g.normals.insert(g.normals.end(), m.normals.begin(), m.normals.end());
        for (const import::Triangle& t : m.triangles)
            g.triangles.push_back(
                {{base + t.v[0], base + t.v[1], base + t.v[2]}, t.surface, t.smooth});
    }
    g.normals.resize(g.vertices.size(), glm::vec3(0.0f));
    for (const import::Sphere& sp : imported->spheres)
        g.spheres.push_back({sp.center, sp.radius, sp.surface});
    for (const import::Plane& p : imported->planes)
        s.planes.push_back({p.point, p.normal, p.surface, std::nullopt});
    for (const import::Light& l : imported->lights) {
        scene::Light light;
        light.position = l.position;
        light.color = l.color;
        light.shadow = true;
        s.lights.push_back(light);
    }
    if (s.lights.empty()) {
        scene::Light light;
        light.position = glm::vec3(10.0f, 10.0f, -10.0f);
        light.shadow = true;
        s.lights.push_back(light);
    }
    // The shadow rays go to the first light; rsrun and POV-Ray light with only that one too.
    s.lights.resize(1);
    b.light = s.lights[0].position;
    scene::Camera camera;
    uint32_t width = 512, height = 512;
    if (imported->camera) {
        const import::Camera& c = *imported->camera;
        camera.position = c.from;
        camera.viewpoint = c.at;
        camera.viewup = c.up;
        width = c.width;
        height = c.height;
        camera.fovX = c.angleDegrees;
        camera.fovY = fovYFor(camera.fovX, width, height);
    }
    b.program.source = b.name;
    b.program.scenes.push_back(std::move(s));
    b.program.jobs.push_back(jobFor(width, height, camera));
    return b;
}

std::string povrayScene(const BenchScene& b) {
    const scene::Scene& s = b.program.scenes[0];
    const scene::Job& j = b.program.jobs[0];
    const scene::Group& g = s.group;
    std::string out;
    out.reserve(g.vertices.size() * 40 + g.triangles.size() * 30 + 4096);
    char buf[256];
    auto vec = [&](glm::vec3 v) {
        std::snprintf(buf, sizeof buf, "<%.9g,%.9g,%.9g>", v.x, v.y, v.z);
        return std::string(buf);
    };
    out += "// " + b.name + ", written by rsbench for POV-Ray 3.7\n";
    out += "#version 3.7;\nglobal_settings { assumed_gamma 1.0 max_trace_level 6 }\n";
    out += "background { rgb 0 }\n";
    std::snprintf(buf, sizeof buf, "%.9g", j.camera.fovX);
    std::string fov = buf;
    // POV-Ray is left-handed with +y up like RayStorm; `angle` is the horizontal field of view.
    out += "camera { perspective location " + vec(j.camera.position) + " sky " +
           vec(j.camera.viewup) + " right x*" + std::to_string(double(j.width) / j.height) +
           " up y angle " + fov + " look_at " + vec(j.camera.viewpoint) + " }\n";
    out += "light_source { " + vec(b.light) + " color rgb 1 }\n";
    out +=
        "#declare Surface = texture { pigment { rgb <0.8,0.8,0.8> } finish { ambient 0 diffuse 1 "
        "phong 0.5 phong_size 12 } }\n";
    for (const scene::Sphere& sp : g.spheres) {
        std::snprintf(buf, sizeof buf, "%.9g", sp.radius);
        out += "sphere { " + vec(sp.center) + ", " + buf + " texture { Surface } }\n";
    }
    if (!g.triangles.empty()) {
        out += "mesh2 {\n vertex_vectors { " + std::to_string(g.vertices.size());
        for (const glm::vec3& v : g.vertices) {
            std::snprintf(buf, sizeof buf, ",\n<%.9g,%.9g,%.9g>", v.x, v.y, v.z);
            out += buf;
        }
        out += " }\n face_indices { " + std::to_string(g.triangles.size());
        for (const scene::Triangle& t : g.triangles) {
            std::snprintf(buf, sizeof buf, ",\n<%u,%u,%u>", t.v[0], t.v[1], t.v[2]);
            out += buf;
        }
        out += " }\n texture { Surface }\n}\n";
    }
    return out;
}

} // namespace rs::bench
