#include "pov_scene.h"

#include "schema/encoding.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace rs::bench {

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string vec(const fb::Vec3& v) {
    return "<" + num(v.x()) + "," + num(v.y()) + "," + num(v.z()) + ">";
}

// Camera vectors in double precision, so that half a pixel is not lost to float rounding.
struct Dir {
    double x, y, z;
    Dir operator+(const Dir& o) const { return {x + o.x, y + o.y, z + o.z}; }
    Dir operator-(const Dir& o) const { return {x - o.x, y - o.y, z - o.z}; }
    Dir operator*(double k) const { return {x * k, y * k, z * k}; }
};

Dir dir(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

Dir cross(const Dir& a, const Dir& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Dir normalized(const Dir& v) {
    return v * (1.0 / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z));
}

std::string vec(const Dir& v) {
    return "<" + num(v.x) + "," + num(v.y) + "," + num(v.z) + ">";
}

double largest(const fb::Vec3& v) {
    return std::max({double(v.x()), double(v.y()), double(v.z())});
}

bool nonzero(const fb::Vec3& v) {
    return largest(v) > 1e-6;
}

// POV-Ray multiplies a finish's ambient by the pigment; RayStorm's ambient is the surface's
// AMBIENT times the world's, whatever the diffuse colour, so the finish carries the quotient.
std::string ambientOver(const fb::Vec3& ambient, const fb::Vec3& pigment) {
    auto q = [](float a, float p) { return p > 1e-4f ? std::min(double(a) / p, 100.0) : 0.0; };
    return "<" + num(q(ambient.x(), pigment.x())) + "," + num(q(ambient.y(), pigment.y())) + "," +
           num(q(ambient.z(), pigment.z())) + ">";
}

std::string material(const fb::Surface& s) {
    const fb::Vec3& d = *s.diffuse();
    const fb::Vec3& t = *s.transpar();
    std::string pigment, finish;
    fb::Vec3 colour = d;
    double filter = largest(t);
    if (filter > 1e-6) {
        // A filtering pigment: light through it takes the TRANSPAR colour, as RayStorm's
        // refracted ray does; its own colour stays the diffuse one.
        fb::Vec3 tint(t.x() / filter, t.y() / filter, t.z() / filter);
        if (!nonzero(d)) colour = tint;
        pigment = "pigment { rgbf <" + num(colour.x()) + "," + num(colour.y()) + "," +
                  num(colour.z()) + "," + num(std::min(filter, 1.0)) + "> }";
    } else {
        pigment = "pigment { rgb " + vec(d) + " }";
    }
    finish = "finish { ambient rgb " + ambientOver(*s.ambient(), colour) + " diffuse " +
             (nonzero(d) ? "1" : "0");
    const fb::Vec3& sp = *s.specular();
    if (nonzero(sp) && s.refexp() > 1e-6f) {
        double amount = (sp.x() + sp.y() + sp.z()) / 3.0;
        finish += " phong " + num(amount) + " phong_size " + num(s.refexp());
    }
    if (nonzero(*s.reflect())) finish += " reflection { rgb " + vec(*s.reflect()) + " }";
    finish += " }";
    std::string interior;
    if (filter > 1e-6) {
        interior = " interior { ior " + num(s.refrindex());
        // RayStorm's object fog keeps 0.5^(length/FOGLEN) of the light; POV-Ray's exponential
        // fade (fade_power 1001) keeps exp(-length/fade_distance).
        if (s.foglen() > 1e-6f)
            interior += " fade_distance " + num(s.foglen() / std::log(2.0)) +
                        " fade_power 1001 fade_color rgb " + vec(t);
        interior += " }";
    }
    return "material { texture { " + pigment + " " + finish + " }" + interior + " }";
}

} // namespace

Expected<PovScene> povScene(const fb::SceneFile& file, uint32_t jobIndex,
                            const PovSampling& sampling) {
    if (!file.jobs() || jobIndex >= file.jobs()->size())
        return makeError("no job " + std::to_string(jobIndex));
    const fb::Job& job = *file.jobs()->Get(jobIndex);
    const fb::Scene& scene = *file.scenes()->Get(job.scene());
    if (scene.actors() && scene.actors()->size() > 0)
        return makeError("the scene has actors; POV-Ray would need a scene per time");

    PovScene out;
    std::set<std::string> notes;
    std::string& s = out.text;
    const fb::Camera& cam = *job.camera();
    const fb::World& world = *job.world();

    s += "// Translated by rsaccuracy from " +
         std::string(file.source() ? file.source()->str() : "?") + ", job " +
         std::to_string(jobIndex) + ", for POV-Ray 3.7\n#version 3.7;\n";
    s += "global_settings { assumed_gamma 1.0 max_trace_level 6 adc_bailout 0.002 ambient_light "
         "rgb " +
         vec(*world.ambient()) + " }\n";
    s += "background { rgb " + vec(*world.background()) + " }\n";

    // Both are left-handed with +y up. RayStorm's FX and FY are the full angles, so over a unit
    // forward vector the picture spans right and up vectors 2·tan(FOV/2) long, built from VIEWUP
    // as lib/render/camera.cpp builds them. RayStorm samples a pixel at its integer coordinate,
    // POV-Ray at its centre: the direction moves half a pixel left and down so that both trace
    // the same rays (the references of scenes/simple.ray went from 33.5 to 39.7 dB PSNR apart).
    const Dir eye = dir(*cam.position());
    const Dir forward = normalized(dir(*cam.viewpoint()) - eye);
    const Dir right = normalized(cross(dir(*cam.viewup()), forward)) *
                      (2.0 * std::tan(cam.fov_x() * M_PI / 360.0));
    const Dir up = normalized(cross(forward, right)) * (2.0 * std::tan(cam.fov_y() * M_PI / 360.0));
    const Dir direction = forward - right * (0.5 / job.width()) - up * (0.5 / job.height());
    s += "camera { perspective location " + vec(eye) + " direction " + vec(direction) + " right " +
         vec(right) + " up " + vec(up);
    if (cam.aperture() > 0.0f && job.antialias()->samples() > 1 && sampling.blurSamples > 0) {
        // POV-Ray's lens is a disk of radius aperture/4 (the samples fill a disk of radius 1/2,
        // scaled by aperture/2); RayStorm's a square of half-side APERTURE. A disk of radius
        // √(4/3)·APERTURE spreads its points as far along each axis (the same mean square),
        // and so blurs an edge as wide: on scenes/dof.ray without its texture, 36.2 dB PSNR from
        // our reference against 35.9 dB at 4·APERTURE and 34.6 dB at 6·APERTURE. RayStorm
        // focuses on a sphere of radius FOCALDIST, POV-Ray on the plane through the point at
        // that distance straight ahead.
        const Dir focus = eye + forward * double(cam.focal_distance());
        s += " aperture " + num(4.0 * std::sqrt(4.0 / 3.0) * cam.aperture()) + " blur_samples " +
             std::to_string(sampling.blurSamples) + " focal_point " + vec(focus) +
             " confidence 0.99 variance 0";
        notes.insert("focal blur: POV-Ray's focal plane for RayStorm's focal sphere");
    }
    s += " }\n";

    if (world.fog_length() > 0.0f) {
        // RayStorm's fog keeps 0.5^(distance/FOGLEN); POV-Ray's keeps exp(-distance/distance).
        double distance = world.fog_length() / std::log(2.0);
        if (world.fog_height() > 0.0f)
            s += "fog { fog_type 2 distance " + num(distance) + " color rgb " +
                 vec(*world.fog_color()) + " fog_offset " + num(world.fog_height()) +
                 " fog_alt 0.01 up y }\n";
        else
            s += "fog { fog_type 1 distance " + num(distance) + " color rgb " +
                 vec(*world.fog_color()) + " }\n";
        notes.insert("global fog approximated by POV-Ray's fog");
    }
    if (world.backdrop() >= 0) notes.insert("backdrop picture left out");
    if (world.reflection_map() >= 0) notes.insert("reflection map left out");

    for (const fb::Light* l : *scene.lights()) {
        s += "light_source { " + vec(*l->position()) + " color rgb " + vec(*l->color());
        if (l->kind() == fb::LightKind::Spot) {
            double half = std::acos(std::clamp(double(l->cos_angle()), -1.0, 1.0)) * 180.0 / M_PI;
            s += " spotlight radius " + num(half * l->falloff_radius()) + " falloff " + num(half) +
                 " tightness 0 point_at " + vec(*l->lookpoint());
            notes.insert("spot cone edges follow POV-Ray's smoothing");
        } else if (l->kind() == fb::LightKind::Directional) {
            s += " parallel point_at " + vec(*l->position()) + "+" + vec(*l->direction());
        }
        if (l->size() > 0.0f && l->shadow() && sampling.areaSide > 1) {
            // RayStorm samples a disk of radius SIZE facing the shaded point, as a circular,
            // oriented POV-Ray area light does. POV-Ray spreads its n points from one end of an
            // axis to the other and jitters each by half a cell, so they reach n/(n−1) of half
            // the axis: axes of 2·SIZE·(n−1)/n cover radius SIZE (on scenes/softshadow.ray a 4×4
            // light came from 39.1 to 40.1 dB PSNR from our reference, as close as 12×12 is).
            const double side = sampling.areaSide;
            std::string n = std::to_string(sampling.areaSide);
            std::string w = num(2.0 * l->size() * (side - 1.0) / side);
            s += " area_light <" + w + ",0,0>, <0,0," + w + ">, " + n + ", " + n +
                 (sampling.adaptiveArea ? " adaptive 1" : "") + " jitter circular orient";
        }
        if (!l->shadow()) s += " shadowless";
        if (l->falloff() > 0.0f) notes.insert("light FALLOFF left out");
        s += " }\n";
    }

    std::vector<std::string> materials;
    for (const fb::Surface* surface : *scene.surfaces()) {
        materials.push_back(material(*surface));
        if (surface->textures() && surface->textures()->size()) notes.insert("textures left out");
        if (surface->brushes() && surface->brushes()->size()) notes.insert("brushes left out");
        if (surface->bright()) notes.insert("BRIGHT left out");
        if (surface->transluc() > 0.0f) notes.insert("translucency left out");
        if (surface->foglen() > 0.0f && nonzero(*surface->transpar()))
            notes.insert("object fog as POV-Ray's fade, which darkens where RayStorm's turns to "
                         "the TRANSPAR colour");
    }
    for (size_t i = 0; i < materials.size(); ++i)
        s += "#declare M" + std::to_string(i) + " = " + materials[i] + "\n";
    auto mat = [](uint32_t i) { return " material { M" + std::to_string(i) + " }"; };

    if (scene.planes())
        for (const fb::Plane* p : *scene.planes()) {
            const fb::Vec3& n = p->normal();
            const fb::Vec3& q = p->point();
            double d = n.x() * q.x() + n.y() * q.y() + n.z() * q.z();
            s += "plane { " + vec(n) + ", " + num(d) + mat(p->surface()) + " }\n";
        }
    for (const fb::Group* g : *scene.groups()) {
        if (g->spheres())
            for (const fb::Sphere* sp : *g->spheres())
                s += "sphere { " + vec(sp->center()) + ", " + num(sp->radius()) +
                     mat(sp->surface()) + " }\n";
        if (!g->triangles() || g->triangles()->size() == 0) continue;
        // One mesh per surface keeps big groups fast to parse.
        std::map<uint32_t, std::string> meshes;
        const auto& v = *g->vertices();
        const bool normals = g->normals() && g->normals()->size() == v.size();
        for (const fb::Triangle* t : *g->triangles()) {
            uint32_t surface = fb::triangleSurface(t->surface_flags());
            bool phong = fb::triangleSmooth(t->surface_flags()) && normals;
            std::string& m = meshes[surface];
            if (phong) {
                const auto& n = *g->normals();
                m += " smooth_triangle { " + vec(*v[t->v0()]) + "," + vec(*n[t->v0()]) + "," +
                     vec(*v[t->v1()]) + "," + vec(*n[t->v1()]) + "," + vec(*v[t->v2()]) + "," +
                     vec(*n[t->v2()]) + " }\n";
            } else {
                m += " triangle { " + vec(*v[t->v0()]) + "," + vec(*v[t->v1()]) + "," +
                     vec(*v[t->v2()]) + " }\n";
            }
        }
        for (const auto& [surface, body] : meshes) s += "mesh {\n" + body + mat(surface) + "\n}\n";
    }
    out.approximations.assign(notes.begin(), notes.end());
    return out;
}

} // namespace rs::bench
