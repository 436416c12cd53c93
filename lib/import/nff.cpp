// Eric Haines' Neutral File Format as the Standard Procedural Databases write it
// (docs/objects.md; the entities are those of Haines' NFF description).
//
// Coordinates. NFF is right-handed and the SPD scenes are z-up; RayStorm is left-handed and
// y-up. Swapping y and z is a mirror, so it turns one handedness into the other: seen from the
// file's own viewpoint (from/at/up swapped the same way) the picture is the SPD reference render,
// not its mirror image, and the SPD's up vector (0, 0, 1) becomes RayStorm's (0, 1, 0). Polygon
// vertex order is reversed with it, so the front side stays the front side.
//
// Materials. `f r g b Kd Ks Shine T ior` follows Haines' shading model, colour·Kd diffuse plus
// Ks·(highlight and mirror reflection) plus T·refraction:
//   diffuse = ambient = (r, g, b)·Kd, specular = reflect = (Ks, Ks, Ks), REFEXP = Shine,
//   transpar = (T, T, T), REFRINDEX = ior (1 where the file gives ior ≤ 0, as the SPD do for
//   opaque objects). The other attributes keep RayStorm's defaults. Identical `f` lines share
//   one surface.
//
// Cylinders and cones (`c`, open surfaces without caps) are tessellated into
// kCylinderSegments quadrilateral strips (two triangles each; one where a radius is 0) with
// smooth normals; negative radii make the inside the front.
#include "import/importers.h"
#include "import/mesh_builder.h"
#include "import/placer.h"
#include "import/triangulate.h"

#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace rs::import {
namespace {

constexpr int kCylinderSegments = 16;

struct Token {
    std::string_view text;
    uint32_t line = 0, column = 0;
};

class Lexer {
  public:
    explicit Lexer(std::string_view text) : text_(text) { advance(); }

    const std::optional<Token>& peek() const { return next_; }
    std::optional<Token> take() {
        std::optional<Token> t = next_;
        advance();
        return t;
    }
    uint32_t line() const { return line_; }
    uint32_t column() const { return uint32_t(pos_ - lineStart_ + 1); }
    // Bytes from the start of the next token to the end.
    size_t remaining() const {
        return next_ ? text_.size() - size_t(next_->text.data() - text_.data()) : 0;
    }

  private:
    void advance() {
        next_.reset();
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (c == '\n') {
                ++pos_, ++line_, lineStart_ = pos_;
            } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
                ++pos_;
            } else if (c == '#') {
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
            } else {
                size_t start = pos_;
                while (pos_ < text_.size() &&
                       !std::isspace(static_cast<unsigned char>(text_[pos_])))
                    ++pos_;
                next_ = Token{text_.substr(start, pos_ - start), line_,
                              uint32_t(start - lineStart_ + 1)};
                return;
            }
        }
    }

    std::string_view text_;
    size_t pos_ = 0, lineStart_ = 0;
    uint32_t line_ = 1;
    std::optional<Token> next_;
};

std::optional<double> parseNumber(std::string_view text) {
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    double v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !finiteAsFloat(v))
        return std::nullopt;
    return v;
}

// NFF (x, y, z) → RayStorm (x, z, y); see the file comment.
glm::dvec3 toWorldAxes(const glm::dvec3& v) {
    return {v.x, v.z, v.y};
}

std::string stem(std::string_view fileName) {
    size_t slash = fileName.find_last_of("/\\");
    if (slash != std::string_view::npos) fileName.remove_prefix(slash + 1);
    size_t dot = fileName.find_last_of('.');
    if (dot != std::string_view::npos && dot > 0) fileName = fileName.substr(0, dot);
    return fileName.empty() ? std::string("nff") : std::string(fileName);
}

class NffReader {
  public:
    NffReader(std::string_view text, std::string_view fileName, const Placement& placement)
        : lex_(text), fileName_(fileName), placer_(placement), mesh_(stem(fileName)) {}

    Expected<ImportedObject> run();

  private:
    Error fail(uint32_t line, uint32_t column, std::string_view what) const {
        return makeError(fileName_ + ":" + std::to_string(line) + ":" + std::to_string(column) +
                             ": NFF: " + std::string(what),
                         err::kObjectRead);
    }
    Error fail(const Token& t, std::string_view what) const { return fail(t.line, t.column, what); }
    Expected<double> number(std::string_view what);
    Expected<glm::dvec3> vector(std::string_view what);
    bool onLine(const Token& keyword) const {
        return lex_.peek() && lex_.peek()->line == keyword.line;
    }
    void skipRestOfLine(const Token& keyword, std::string_view why);
    uint32_t surface();

    Expected<void> viewpoint(const Token& v);
    Expected<void> light(const Token& l);
    Expected<void> fill(const Token& f);
    Expected<void> cone(const Token& c);
    Expected<void> sphere(const Token& s);
    Expected<void> polygon(const Token& p, bool withNormals);

    Lexer lex_;
    std::string fileName_;
    Placer placer_;
    ImportedObject out_;
    MeshAssembler mesh_;
    std::optional<uint32_t> current_;
    std::map<std::array<double, 8>, uint32_t> fills_;
};

Expected<double> NffReader::number(std::string_view what) {
    std::optional<Token> t = lex_.take();
    if (!t)
        return fail(lex_.line(), lex_.column(),
                    "file ends where " + std::string(what) + " (a number) should follow");
    std::optional<double> v = parseNumber(t->text);
    if (!v)
        return fail(*t, "expected " + std::string(what) + " (a finite number), found '" +
                            std::string(t->text.substr(0, 40)) + "'");
    return *v;
}

Expected<glm::dvec3> NffReader::vector(std::string_view what) {
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
        auto n = number(what);
        if (!n) return n.error();
        v[i] = *n;
    }
    return v;
}

void NffReader::skipRestOfLine(const Token& keyword, std::string_view why) {
    if (!onLine(keyword)) return;
    warnOnce(out_, std::string(why));
    while (onLine(keyword)) lex_.take();
}

uint32_t NffReader::surface() {
    if (!current_) {
        Surface s;
        s.name = "default";
        current_ = uint32_t(out_.surfaces.size());
        out_.surfaces.push_back(std::move(s));
    }
    return *current_;
}

Expected<ImportedObject> NffReader::run() {
    out_.format = "NFF";
    bool first = true;
    while (std::optional<Token> t = lex_.take()) {
        std::string_view k = t->text;
        if (first && k == "nff")
            return fail(*t, "this is Sense8 WorldToolKit NFF (header line 'nff'), a different "
                            "format from Haines' NFF; it is not supported");
        first = false;
        Expected<void> r;
        if (k == "v") {
            r = viewpoint(*t);
        } else if (k == "b") {
            auto c = vector("a background colour component");
            if (!c) return c.error();
            out_.background = glm::vec3(*c);
            skipRestOfLine(*t, "extra values after 'b' ignored");
        } else if (k == "l") {
            r = light(*t);
        } else if (k == "f" || k == "fp") {
            if (k == "fp") warnOnce(out_, "'fp' read as 'f'");
            r = fill(*t);
        } else if (k == "c") {
            r = cone(*t);
        } else if (k == "s") {
            r = sphere(*t);
        } else if (k == "p" || k == "pp") {
            r = polygon(*t, k == "pp");
        } else if (k == "tess") {
            warnOnce(out_, "'tess' (an assimp extension) ignored");
            while (onLine(*t)) lex_.take();
        } else {
            return fail(*t, "unknown NFF entity '" + std::string(k.substr(0, 40)) + "'");
        }
        if (!r) return r.error();
    }
    if (!mesh_.empty()) out_.meshes.push_back(mesh_.finish());
    return std::move(out_);
}

Expected<void> NffReader::viewpoint(const Token& v) {
    Camera cam;
    bool from = false, at = false, up = false, angle = false, hither = false, resolution = false;
    glm::dvec3 f(0.0), a(0.0), u(0.0, 0.0, 1.0);
    while (lex_.peek()) {
        Token t = *lex_.peek();
        std::string_view k = t.text;
        if (k == "from" || k == "at" || k == "up") {
            lex_.take();
            auto vec = vector(std::string(k) + " coordinate");
            if (!vec) return vec.error();
            (k == "from" ? f : k == "at" ? a : u) = *vec;
            (k == "from" ? from : k == "at" ? at : up) = true;
        } else if (k == "angle" || k == "hither" || k == "yon") {
            lex_.take();
            auto n = number(k);
            if (!n) return n.error();
            if (k == "angle") {
                if (!(*n > 0 && *n < 180)) return fail(t, "angle must lie between 0 and 180");
                cam.angleDegrees = float(*n), angle = true;
            } else if (k == "hither") {
                cam.hither = float(*n), hither = true;
            }
        } else if (k == "resolution") {
            lex_.take();
            for (uint32_t* dim : {&cam.width, &cam.height}) {
                std::optional<Token> n = lex_.take();
                uint32_t value = 0;
                if (!n) return fail(lex_.line(), lex_.column(), "file ends inside 'resolution'");
                auto [end, ec] =
                    std::from_chars(n->text.data(), n->text.data() + n->text.size(), value);
                if (ec != std::errc() || end != n->text.data() + n->text.size() || value == 0 ||
                    value > 65536)
                    return fail(*n, "resolution needs two whole numbers 1..65536");
                *dim = value;
            }
            resolution = true;
        } else {
            break;
        }
    }
    if (!from || !at || !up || !angle)
        return fail(v, "viewpoint needs 'from', 'at', 'up' and 'angle'");
    if (f == a) return fail(v, "viewpoint 'from' and 'at' are the same point");
    if (!hither) warnOnce(out_, "viewpoint without 'hither'; 1 used");
    if (!resolution) warnOnce(out_, "viewpoint without 'resolution'; 512 x 512 used");
    cam.from = glm::vec3(placer_.point(toWorldAxes(f)));
    cam.at = glm::vec3(placer_.point(toWorldAxes(a)));
    cam.up = glm::vec3(placer_.scale() * placer_.direction(toWorldAxes(u)));
    if (out_.camera) warnOnce(out_, "more than one viewpoint; the last is used");
    out_.camera = cam;
    return {};
}

Expected<void> NffReader::light(const Token& l) {
    auto p = vector("a light coordinate");
    if (!p) return p.error();
    Light light{glm::vec3(placer_.point(toWorldAxes(*p))), glm::vec3(1.0f)};
    if (onLine(l)) {
        auto c = vector("a light colour component");
        if (!c) return c.error();
        light.color = glm::vec3(*c);
    }
    skipRestOfLine(l, "extra values after 'l' ignored");
    out_.lights.push_back(light);
    return {};
}

Expected<void> NffReader::fill(const Token& f) {
    std::array<double, 8> v{0, 0, 0, 0, 0, 0, 0, 1};
    int count = 0;
    while (count < 8 && onLine(f) && parseNumber(lex_.peek()->text)) {
        v[count++] = *parseNumber(lex_.take()->text);
    }
    if (count < 6) {
        if (lex_.peek() && onLine(f))
            return fail(*lex_.peek(), "expected a number in 'f r g b Kd Ks Shine T ior'");
        return fail(f, "'f' needs at least r g b Kd Ks Shine (T and ior may be left out)");
    }
    if (count < 8) warnOnce(out_, "'f' without T or ior; 0 and 1 used");
    skipRestOfLine(f, "extra values after 'f' (e.g. a texture name) ignored");
    auto [it, inserted] = fills_.try_emplace(v, 0u);
    if (inserted) {
        Surface s;
        s.name = "nff" + std::to_string(fills_.size());
        SurfaceAttributes& a = s.attributes;
        glm::vec3 colour{float(v[0]), float(v[1]), float(v[2])};
        a.diffuse = a.ambient = colour * float(v[3]);
        a.specular = a.reflect = glm::vec3(float(v[4]));
        a.refexp = float(v[5]);
        a.transpar = glm::vec3(float(v[6]));
        a.refrindex = v[7] > 0 ? float(v[7]) : 1.0f;
        it->second = uint32_t(out_.surfaces.size());
        out_.surfaces.push_back(std::move(s));
    }
    current_ = it->second;
    return {};
}

Expected<void> NffReader::sphere(const Token& s) {
    auto c = vector("a sphere centre coordinate");
    if (!c) return c.error();
    auto r = number("the sphere radius");
    if (!r) return r.error();
    if (!(*r > 0)) return fail(s, "sphere radius must be positive");
    skipRestOfLine(s, "extra values after 's' (e.g. tessellation hints) ignored");
    double radius = *r * std::fabs(placer_.scale().x);
    if (radius == 0) {
        warnOnce(out_, "sphere scaled to radius 0 left out");
        return {};
    }
    out_.spheres.push_back({glm::vec3(placer_.point(toWorldAxes(*c))), float(radius), surface()});
    return {};
}

Expected<void> NffReader::cone(const Token& c) {
    auto base = vector("a cone base coordinate");
    if (!base) return base.error();
    auto r0 = number("the base radius");
    if (!r0) return r0.error();
    auto apex = vector("a cone apex coordinate");
    if (!apex) return apex.error();
    auto r1 = number("the apex radius");
    if (!r1) return r1.error();
    if ((*r0 > 0 && *r1 < 0) || (*r0 < 0 && *r1 > 0))
        return fail(c, "cone radii must have the same sign (negative = inside visible)");
    const bool inside = *r0 < 0 || *r1 < 0;
    const double rb = std::fabs(*r0), ra = std::fabs(*r1);
    glm::dvec3 axis = *apex - *base;
    double length = glm::length(axis);
    if (length == 0) return fail(c, "cone base and apex are the same point");
    glm::dvec3 w = axis / length;
    glm::dvec3 helper = std::fabs(w.x) < 0.6   ? glm::dvec3(1, 0, 0)
                        : std::fabs(w.y) < 0.6 ? glm::dvec3(0, 1, 0)
                                               : glm::dvec3(0, 0, 1);
    glm::dvec3 e1 = glm::normalize(glm::cross(w, helper)), e2 = glm::cross(w, e1);
    const uint32_t surf = surface();
    uint32_t first = 0;
    for (int i = 0; i < kCylinderSegments; ++i) {
        double theta = 2.0 * M_PI * i / kCylinderSegments;
        glm::dvec3 radial = std::cos(theta) * e1 + std::sin(theta) * e2;
        glm::dvec3 n = glm::normalize(radial + ((rb - ra) / length) * w);
        if (inside) n = -n;
        glm::dvec3 wn = placer_.normal(toWorldAxes(n));
        uint32_t b = mesh_.addVertex(placer_.point(toWorldAxes(*base + rb * radial)), wn);
        mesh_.addVertex(placer_.point(toWorldAxes(*apex + ra * radial)), wn);
        if (i == 0) first = b;
    }
    for (int i = 0; i < kCylinderSegments; ++i) {
        uint32_t bi = first + 2 * i, ai = bi + 1;
        uint32_t bj = first + 2 * ((i + 1) % kCylinderSegments), aj = bj + 1;
        // Outside-facing in NFF's frame: (bi, bj, aj) and (bi, aj, ai); the world mirror
        // reverses each, and the inside reverses again.
        auto emit = [&](uint32_t x, uint32_t y, uint32_t z) {
            if (inside)
                mesh_.addTriangle(x, y, z, surf, true);
            else
                mesh_.addTriangle(x, z, y, surf, true);
        };
        if (rb > 0) emit(bi, bj, aj);
        if (ra > 0) emit(bi, aj, ai);
        if (rb == 0 && ra == 0) emit(bi, bj, aj);
    }
    return {};
}

Expected<void> NffReader::polygon(const Token& p, bool withNormals) {
    std::optional<Token> countToken = lex_.take();
    if (!countToken) return fail(p, "polygon without a vertex count");
    uint64_t count = 0;
    auto [end, ec] = std::from_chars(countToken->text.data(),
                                     countToken->text.data() + countToken->text.size(), count);
    if (ec != std::errc() || end != countToken->text.data() + countToken->text.size())
        return fail(*countToken, "polygon vertex count must be a whole number");
    if (count < 3) return fail(*countToken, "a polygon needs at least 3 vertices");
    // Each vertex takes at least 3 (6 with a normal) one-digit numbers and their separators;
    // checked before anything is allocated.
    const uint64_t perVertex = withNormals ? 12 : 6;
    if (count > (lex_.remaining() + 1) / perVertex)
        return fail(*countToken, "vertex count " + std::to_string(count) +
                                     " is more than the rest of the file can hold");
    std::vector<glm::dvec3> points(count), normals;
    if (withNormals) normals.resize(count);
    for (size_t i = 0; i < count; ++i) {
        auto v = vector("a vertex coordinate");
        if (!v) return v.error();
        points[i] = *v;
        if (withNormals) {
            auto n = vector("a vertex normal component");
            if (!n) return n.error();
            normals[i] = *n;
        }
    }
    glm::dvec3 faceNormal = polygonNormal(points);
    bool fanned = false;
    auto triangles = triangulate(points, faceNormal, &fanned);
    if (fanned) warnOnce(out_, "a concave polygon too large to cut into ears was fanned");
    double len = glm::length(faceNormal);
    glm::dvec3 unit = len > 0 ? faceNormal / len : glm::dvec3(0.0);
    bool smooth = withNormals;
    for (const glm::dvec3& n : normals) smooth = smooth && glm::length(n) > 0;
    if (withNormals && !smooth) warnOnce(out_, "a 'pp' vertex normal of length 0; made flat");
    const uint32_t surf = surface();
    uint32_t first = 0;
    for (size_t i = 0; i < count; ++i) {
        glm::dvec3 n = smooth ? normals[i] / glm::length(normals[i]) : unit;
        uint32_t index =
            mesh_.addVertex(placer_.point(toWorldAxes(points[i])), placer_.normal(toWorldAxes(n)));
        if (i == 0) first = index;
    }
    for (const auto& t : triangles)
        mesh_.addTriangle(first + t[0], first + t[2], first + t[1], surf, smooth);
    return {};
}

} // namespace

Expected<ImportedObject> importNff(std::span<const uint8_t> bytes, std::string_view fileName,
                                   const Placement& placement) {
    std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return NffReader(text, fileName, placement).run();
}

} // namespace rs::import
