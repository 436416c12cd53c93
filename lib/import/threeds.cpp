// 3D Studio .3ds meshes and materials (docs/objects.md; the public 3DS chunk list).
//
// Read: 4D4D main → 3D3D editor → AFFF materials (A000 name, A010/A020/A030 colours, A040
// shininess, A050 transparency) and 4000 named objects → 4100 triangle meshes (4110 points, 4120
// faces with 4130 material groups and 4150 smoothing groups, 4160 local matrix). Everything else,
// the B000 keyframer included, is skipped after its length has been checked: the 4110 points
// are already in world coordinates, and the keyframer only animates them.
#include "import/importers.h"
#include "import/mesh_builder.h"
#include "import/placer.h"

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace rs::import {
namespace {

constexpr std::string_view kFormat = "3DS";

std::string hexId(uint16_t id) {
    char text[8];
    std::snprintf(text, sizeof text, "%04X", id);
    return text;
}

struct Chunk {
    uint16_t id;
    size_t offset; // of the header
    size_t body, end;
    size_t size() const { return end - body; }
};

struct Material {
    std::string name;
    SurfaceAttributes attributes;
};

class ThreeDsReader {
  public:
    ThreeDsReader(std::span<const uint8_t> bytes, std::string_view fileName,
                  const Placement& placement)
        : bytes_(bytes), fileName_(fileName), placer_(placement) {}

    Expected<ImportedObject> run();

  private:
    Error fail(const Chunk& c, std::string_view what) const {
        return chunkError(fileName_, kFormat, hexId(c.id), c.offset, what);
    }
    // Splits [begin, end) of `parent` into chunks.
    Expected<std::vector<Chunk>> children(const Chunk& parent, size_t begin) const;
    Expected<void> editor(const Chunk& c);
    Expected<void> material(const Chunk& c);
    Expected<glm::vec3> colour(const Chunk& c) const;
    Expected<float> percent(const Chunk& c) const;
    Expected<void> object(const Chunk& c);
    Expected<void> trimesh(const Chunk& c, const std::string& name);
    uint32_t defaultSurface();
    const uint8_t* at(size_t offset) const { return bytes_.data() + offset; }

    std::span<const uint8_t> bytes_;
    std::string fileName_;
    Placer placer_;
    ImportedObject out_;
    std::map<std::string, uint32_t> materials_; // name → surface index
    std::optional<uint32_t> default_;
};

Expected<std::vector<Chunk>> ThreeDsReader::children(const Chunk& parent, size_t begin) const {
    std::vector<Chunk> list;
    size_t pos = begin;
    while (pos < parent.end) {
        if (parent.end - pos < 6)
            return fail(parent, std::to_string(parent.end - pos) + " stray byte(s) at offset " +
                                    std::to_string(pos) + " where a chunk header (6) should be");
        Chunk c{le16(at(pos)), pos, pos + 6, 0};
        uint64_t length = le32(at(pos + 2));
        if (length < 6)
            return fail(c, "length " + std::to_string(length) + " is shorter than its header");
        if (length > parent.end - pos)
            return fail(c, "length " + std::to_string(length) +
                               " runs past the end of its parent " + hexId(parent.id) + " (" +
                               std::to_string(parent.end - pos) + " bytes left)");
        c.end = pos + size_t(length);
        list.push_back(c);
        pos = c.end;
    }
    return list;
}

Expected<ImportedObject> ThreeDsReader::run() {
    out_.format = std::string(kFormat);
    Chunk main{0x4D4D, 0, 6, 0};
    if (bytes_.size() < 6)
        return fail(main, "the file has " + std::to_string(bytes_.size()) +
                              " bytes, too few for a chunk header (6)");
    main.id = le16(at(0));
    uint64_t length = le32(at(2));
    if (main.id != 0x4D4D) return fail(main, "the file does not start with a 4D4D main chunk");
    if (length < 6) return fail(main, "length " + std::to_string(length) + " is too small");
    if (length > bytes_.size())
        return fail(main, "length " + std::to_string(length) + " runs past the end of the file (" +
                              std::to_string(bytes_.size()) + " bytes; truncated)");
    if (length < bytes_.size()) warnOnce(out_, "data after the main chunk ignored");
    main.end = size_t(length);
    auto parts = children(main, main.body);
    if (!parts) return parts.error();
    bool sawEditor = false;
    for (const Chunk& c : *parts) {
        if (c.id == 0x3D3D) {
            sawEditor = true;
            if (auto r = editor(c); !r) return r.error();
        }
    }
    if (!sawEditor) return fail(main, "the file has no 3D3D editor (mesh) block");
    return std::move(out_);
}

Expected<void> ThreeDsReader::editor(const Chunk& c) {
    auto parts = children(c, c.body);
    if (!parts) return parts.error();
    // Materials may follow the objects that use them.
    for (const Chunk& part : *parts)
        if (part.id == 0xAFFF)
            if (auto r = material(part); !r) return r;
    for (const Chunk& part : *parts)
        if (part.id == 0x4000)
            if (auto r = object(part); !r) return r;
    return {};
}

Expected<glm::vec3> ThreeDsReader::colour(const Chunk& c) const {
    auto parts = children(c, c.body);
    if (!parts) return parts.error();
    // 0011/0010 are the colour as shown; 0012/0013 the gamma-corrected copy some writers add.
    std::optional<glm::vec3> plain, linear;
    for (const Chunk& part : *parts) {
        bool bytes = part.id == 0x0011 || part.id == 0x0012;
        bool floats = part.id == 0x0010 || part.id == 0x0013;
        if (!bytes && !floats) continue;
        if (part.size() < (bytes ? 3u : 12u)) return fail(part, "colour chunk too short");
        glm::vec3 v;
        if (bytes) {
            v = glm::vec3(at(part.body)[0], at(part.body)[1], at(part.body)[2]) / 255.0f;
        } else {
            v = {lef32(at(part.body)), lef32(at(part.body + 4)), lef32(at(part.body + 8))};
            if (!finiteAsFloat(glm::dvec3(v))) return fail(part, "colour is not a finite number");
        }
        auto& slot = (part.id == 0x0011 || part.id == 0x0010) ? plain : linear;
        if (!slot) slot = v;
    }
    if (plain) return *plain;
    if (linear) return *linear;
    return fail(c, "has no colour sub-chunk");
}

Expected<float> ThreeDsReader::percent(const Chunk& c) const {
    auto parts = children(c, c.body);
    if (!parts) return parts.error();
    for (const Chunk& part : *parts) {
        // 0030 is an integer percentage, 0031 a float fraction (1.0 = 100 %).
        if (part.id == 0x0030) {
            if (part.size() < 2) return fail(part, "percentage chunk too short");
            return float(le16(at(part.body))) / 100.0f;
        }
        if (part.id == 0x0031) {
            if (part.size() < 4) return fail(part, "percentage chunk too short");
            float v = lef32(at(part.body));
            if (!std::isfinite(v)) return fail(part, "percentage is not a finite number");
            return v;
        }
    }
    return fail(c, "has no percentage sub-chunk");
}

Expected<void> ThreeDsReader::material(const Chunk& c) {
    auto parts = children(c, c.body);
    if (!parts) return parts.error();
    Surface s;
    SurfaceAttributes& a = s.attributes;
    std::optional<float> transparency;
    for (const Chunk& part : *parts) {
        switch (part.id) {
        case 0xA000: {
            const char* text = reinterpret_cast<const char*>(at(part.body));
            s.name.assign(text, strnlen(text, part.size()));
            break;
        }
        case 0xA010:
        case 0xA020:
        case 0xA030: {
            auto v = colour(part);
            if (!v) return v.error();
            (part.id == 0xA010 ? a.ambient : part.id == 0xA020 ? a.diffuse : a.specular) = *v;
            break;
        }
        case 0xA040: {
            auto v = percent(part);
            if (!v) return v.error();
            a.refexp = *v * 100.0f;
            break;
        }
        case 0xA050: {
            auto v = percent(part);
            if (!v) return v.error();
            transparency = *v;
            break;
        }
        default:
            break;
        }
    }
    if (transparency) a.transpar = *transparency * a.diffuse;
    if (materials_.count(s.name)) warnOnce(out_, "material '" + s.name + "' defined twice");
    materials_[s.name] = uint32_t(out_.surfaces.size());
    out_.surfaces.push_back(std::move(s));
    return {};
}

uint32_t ThreeDsReader::defaultSurface() {
    if (!default_) {
        // What the original gave faces without a material (docs/objects.md, "Surfaces").
        Surface s;
        s.name = "default";
        s.attributes.diffuse = glm::vec3(0.9f);
        s.attributes.ambient = glm::vec3(0.1f);
        s.attributes.refexp = 49.0f;
        default_ = uint32_t(out_.surfaces.size());
        out_.surfaces.push_back(std::move(s));
    }
    return *default_;
}

Expected<void> ThreeDsReader::object(const Chunk& c) {
    const char* text = reinterpret_cast<const char*>(at(c.body));
    size_t length = strnlen(text, c.size());
    if (length == c.size()) return fail(c, "object name is not terminated");
    std::string name(text, length);
    auto parts = children(c, c.body + length + 1);
    if (!parts) return parts.error();
    for (const Chunk& part : *parts) {
        if (part.id == 0x4100) {
            if (auto r = trimesh(part, name); !r) return r;
        } else if (part.id == 0x4600) {
            warnOnce(out_, "3DS lights are not imported");
        } else if (part.id == 0x4700) {
            warnOnce(out_, "3DS cameras are not imported");
        }
    }
    return {};
}

Expected<void> ThreeDsReader::trimesh(const Chunk& c, const std::string& name) {
    auto parts = children(c, c.body);
    if (!parts) return parts.error();
    MeshSource source;
    source.name = name;
    ObjectNode node;
    node.name = name;
    struct RawFace {
        uint16_t a, b, c;
    };
    std::vector<RawFace> faces;
    std::vector<uint32_t> faceSurface, faceGroups;
    const Chunk* faceChunk = nullptr;
    bool hasPoints = false;

    for (const Chunk& part : *parts) {
        if (part.id == 0x4110) {
            if (part.size() < 2) return fail(part, "point list too short for its count");
            size_t n = le16(at(part.body));
            if (part.size() < 2 + 12 * n)
                return fail(part, "count " + std::to_string(n) + " needs " +
                                      std::to_string(2 + 12 * n) + " bytes but the chunk has " +
                                      std::to_string(part.size()));
            if (hasPoints) warnOnce(out_, "object '" + name + "' has two point lists; last used");
            hasPoints = true;
            source.points.resize(n);
            for (size_t i = 0; i < n; ++i) {
                const uint8_t* p = at(part.body + 2 + 12 * i);
                glm::dvec3 v(lef32(p), lef32(p + 4), lef32(p + 8));
                if (!finiteAsFloat(v))
                    return fail(part, "point " + std::to_string(i) + " (byte offset " +
                                          std::to_string(part.body + 2 + 12 * i) +
                                          ") is not a finite number");
                source.points[i] = placer_.point(v);
            }
        } else if (part.id == 0x4120) {
            if (part.size() < 2) return fail(part, "face list too short for its count");
            size_t n = le16(at(part.body));
            if (part.size() < 2 + 8 * n)
                return fail(part, "count " + std::to_string(n) + " needs " +
                                      std::to_string(2 + 8 * n) + " bytes but the chunk has " +
                                      std::to_string(part.size()));
            faceChunk = &part;
            faces.resize(n);
            for (size_t i = 0; i < n; ++i) {
                const uint8_t* p = at(part.body + 2 + 8 * i);
                faces[i] = {le16(p), le16(p + 2), le16(p + 4)};
            }
            faceSurface.assign(n, UINT32_MAX);
            faceGroups.assign(n, 0);
            auto subs = children(part, part.body + 2 + 8 * n);
            if (!subs) return subs.error();
            for (const Chunk& sub : *subs) {
                if (sub.id == 0x4130) {
                    const char* mat = reinterpret_cast<const char*>(at(sub.body));
                    size_t len = strnlen(mat, sub.size());
                    if (len + 3 > sub.size()) return fail(sub, "material group too short");
                    std::string matName(mat, len);
                    size_t count = le16(at(sub.body + len + 1));
                    size_t list = sub.body + len + 3;
                    if (sub.end - list < 2 * count)
                        return fail(sub, "count " + std::to_string(count) +
                                             " needs more bytes than the chunk has");
                    auto found = materials_.find(matName);
                    if (found == materials_.end())
                        warnOnce(out_, "material '" + matName + "' is not defined; default used");
                    uint32_t surface = found != materials_.end() ? found->second : defaultSurface();
                    for (size_t i = 0; i < count; ++i) {
                        size_t face = le16(at(list + 2 * i));
                        if (face >= n)
                            return fail(sub, "entry " + std::to_string(i) + " (byte offset " +
                                                 std::to_string(list + 2 * i) + ") names face " +
                                                 std::to_string(face) + " but there are " +
                                                 std::to_string(n) + " faces");
                        faceSurface[face] = surface;
                    }
                } else if (sub.id == 0x4150) {
                    if (sub.size() < 4 * n)
                        return fail(sub, "has " + std::to_string(sub.size()) + " bytes for " +
                                             std::to_string(n) + " faces (needs 4 each)");
                    for (size_t i = 0; i < n; ++i) faceGroups[i] = le32(at(sub.body + 4 * i));
                }
            }
        } else if (part.id == 0x4160) {
            if (part.size() < 48) return fail(part, "local matrix needs 48 bytes");
            glm::dvec3 row[4];
            for (int r = 0; r < 4; ++r)
                for (int k = 0; k < 3; ++k) row[r][k] = lef32(at(part.body + 12 * r + 4 * k));
            bool finite = true;
            for (const glm::dvec3& v : row) finite = finite && finiteAsFloat(v);
            if (!finite) return fail(part, "local matrix is not finite");
            node.position = glm::vec3(placer_.point(row[3]));
            glm::vec3* axes[3] = {&node.xAxis, &node.yAxis, &node.zAxis};
            for (int k = 0; k < 3; ++k) {
                double len = glm::length(row[k]);
                *axes[k] = glm::vec3(len > 0 ? placer_.direction(row[k] / len) : row[k]);
                node.size[k] = float(len * placer_.scale()[k]);
            }
        }
    }

    const size_t points = source.points.size();
    source.faces.reserve(faces.size());
    for (size_t i = 0; i < faces.size(); ++i) {
        const RawFace& f = faces[i];
        for (uint16_t v : {f.a, f.b, f.c})
            if (v >= points)
                return fail(*faceChunk, "face " + std::to_string(i) + " (byte offset " +
                                            std::to_string(faceChunk->body + 2 + 8 * i) +
                                            ") uses point " + std::to_string(v) +
                                            " but there are " + std::to_string(points) + " points");
        uint32_t surface = faceSurface[i] != UINT32_MAX ? faceSurface[i] : defaultSurface();
        source.faces.push_back({{f.a, f.c, f.b}, surface, false, faceGroups[i]});
    }
    node.mesh = int(out_.meshes.size());
    out_.meshes.push_back(buildMesh(source, SmoothingRule::SmoothingGroups));
    out_.nodes.push_back(std::move(node));
    return {};
}

} // namespace

Expected<ImportedObject> import3ds(std::span<const uint8_t> bytes, std::string_view fileName,
                                   const Placement& placement) {
    return ThreeDsReader(bytes, fileName, placement).run();
}

} // namespace rs::import
