// Imagine TDDD objects (docs/objects.md; the layout of /work/shared/data/tddd/README.md,
// written from the public Imagine 3.0 object format description).
//
// The file is read in two passes: the chunk walk collects every DESC as stored, then the objects
// are converted and placed, because the pivot is the first POSI of the whole file.
#include "import/importers.h"
#include "import/mesh_builder.h"
#include "import/placer.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace rs::import {
namespace {

constexpr std::string_view kFormat = "TDDD";

using Rgb = std::array<uint8_t, 3>;

struct ColourList {
    std::vector<Rgb> values;
    size_t offset = 0;
    bool present = false;
};

struct RawTexture {
    uint16_t flags = 0;
    glm::dvec3 pos{0.0}, axis[3], size{1.0};
    std::array<float, 16> params{};
    std::string name;
};

struct RawBrush {
    uint16_t type = 0, wrap = 0;
    glm::dvec3 pos{0.0}, axis[3], size{1.0};
    std::string name;
};

// One DESC as stored in the file (file coordinates, nothing converted yet).
struct Desc {
    size_t offset = 0;
    int parent = -1;
    std::string name;
    glm::dvec3 posi{0.0};
    glm::dvec3 axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    glm::dvec3 size{1.0};
    uint16_t shape = 2, lamp = 0;
    std::vector<glm::dvec3> points;
    std::vector<std::array<uint16_t, 2>> edges;
    std::vector<std::array<uint16_t, 3>> faces;
    size_t edgeOffset = 0, faceOffset = 0;
    std::vector<uint8_t> edgeFlags;
    size_t eflgOffset = 0;
    bool hasEflg = false;
    Rgb colr{255, 255, 255}, refl{0, 0, 0}, tran{0, 0, 0}, spc1{255, 255, 255};
    ColourList clst, rlst, tlst;
    bool hasPrp1 = false;
    std::array<uint8_t, 8> prp1{};
    double fog = 0;
    std::vector<RawTexture> textures;
    std::vector<RawBrush> brushes;
};

// Imagine is z-up; RayStorm is y-up (docs/objects.md, "Placement").
glm::dvec3 toWorldAxes(const glm::dvec3& v) {
    return {v.x, v.z, v.y};
}

double fract(const uint8_t* p) {
    return double(int32_t(be32(p))) / 65536.0;
}
glm::dvec3 fractVector(const uint8_t* p) {
    return {fract(p), fract(p + 4), fract(p + 8)};
}
Rgb colourBytes(const uint8_t* p) {
    return {p[1], p[2], p[3]};
}
glm::vec3 internalColour(const Rgb& c) {
    return glm::vec3(c[0], c[1], c[2]) / 255.0f;
}

std::string fixedString(const uint8_t* p, size_t length) {
    size_t n = 0;
    while (n < length && p[n] != 0) ++n;
    return std::string(reinterpret_cast<const char*>(p), n);
}

bool endsWithItx(const std::string& name) {
    if (name.size() < 4) return false;
    std::string tail = name.substr(name.size() - 4);
    for (char& c : tail) c = char(std::tolower(static_cast<unsigned char>(c)));
    return tail == ".itx";
}

class TdddReader {
  public:
    TdddReader(std::span<const uint8_t> bytes, std::string_view fileName,
               const Placement& placement)
        : bytes_(bytes), fileName_(fileName), placement_(placement) {}

    Expected<ImportedObject> run();

  private:
    Error fail(std::string_view id, size_t offset, std::string_view what) const {
        return chunkError(fileName_, kFormat, id, offset, what);
    }
    Expected<void> walk(size_t begin, size_t end, std::string_view parentId);
    Expected<void> descChunk(Desc& desc, std::string_view id, size_t offset, const uint8_t* body,
                             size_t size);
    Expected<void> build(const Desc& desc, const Placer& placer);
    Surface makeSurface(const Desc& desc, const Placer& placer) const;

    std::span<const uint8_t> bytes_;
    std::string fileName_;
    Placement placement_;
    ImportedObject out_;
    std::vector<Desc> descs_;
    std::vector<size_t> parsing_; // DESCs whose chunks are being read (innermost last)
    std::vector<int> open_;       // DESCs not yet closed by TOBJ (innermost last)
    std::optional<glm::dvec3> pivot_;
    size_t depth_ = 0;
    static constexpr size_t kMaxDepth = 256;
};

Expected<ImportedObject> TdddReader::run() {
    out_.format = std::string(kFormat);
    const size_t length = bytes_.size();
    if (length < 12)
        return fail("FORM", 0,
                    "the file has " + std::to_string(length) +
                        " bytes, too few for an IFF FORM header (12)");
    if (std::memcmp(bytes_.data(), "FORM", 4) != 0 || std::memcmp(bytes_.data() + 8, "TDDD", 4))
        return fail(printableId(bytes_.data(), 4), 0, "not an IFF FORM of type TDDD");
    uint64_t formSize = be32(bytes_.data() + 4);
    if (formSize < 4)
        return fail("FORM", 0, "size " + std::to_string(formSize) + " is too small for a FORM");
    if (formSize > length - 8)
        return fail("FORM", 0,
                    "claims " + std::to_string(formSize) + " bytes but the file has only " +
                        std::to_string(length - 8) + " after the header (truncated file)");
    if (auto r = walk(12, size_t(8 + formSize), "FORM"); !r) return r.error();
    if (!open_.empty())
        warnOnce(out_, std::to_string(open_.size()) + " object(s) not closed by TOBJ");
    if (descs_.empty()) return fail("FORM", 0, "the file holds no object (no DESC chunk)");

    Placer placer(placement_, pivot_.value_or(glm::dvec3(0.0)));
    for (size_t i = 0; i < descs_.size(); ++i)
        if (auto r = build(descs_[i], placer); !r) return r.error();
    return std::move(out_);
}

Expected<void> TdddReader::walk(size_t begin, size_t end, std::string_view parentId) {
    size_t at = begin;
    while (at < end) {
        if (end - at < 8)
            return fail(parentId, at,
                        std::to_string(end - at) + " stray byte(s) where a chunk header (8) "
                                                   "should start");
        const uint8_t* header = bytes_.data() + at;
        std::string id = printableId(header, 4);
        uint64_t size = be32(header + 4);
        uint64_t room = end - (at + 8);
        if (size > room)
            return fail(id, at,
                        "claims " + std::to_string(size) + " bytes but only " +
                            std::to_string(room) + " remain in '" + std::string(parentId) + "'");
        const size_t body = at + 8;
        // Containers nest only a few levels in real files; the bound keeps a hostile file from
        // exhausting the stack.
        if ((id == "OBJ " || id == "DESC") && parsing_.size() + depth_ >= kMaxDepth)
            return fail(id, at, "containers nested deeper than " + std::to_string(kMaxDepth));
        if (id == "OBJ ") {
            ++depth_;
            auto r = walk(body, body + size_t(size), id);
            --depth_;
            if (!r) return r;
        } else if (id == "DESC") {
            Desc desc;
            desc.offset = at;
            desc.parent = open_.empty() ? -1 : open_.back();
            descs_.push_back(std::move(desc));
            parsing_.push_back(descs_.size() - 1);
            if (auto r = walk(body, body + size_t(size), id); !r) return r;
            open_.push_back(int(parsing_.back()));
            parsing_.pop_back();
        } else if (id == "TOBJ") {
            if (open_.empty()) return fail(id, at, "TOBJ without an open object (DESC)");
            open_.pop_back();
        } else if (parsing_.empty()) {
            warnOnce(out_, "chunk '" + id + "' outside an object description ignored");
        } else {
            if (auto r =
                    descChunk(descs_[parsing_.back()], id, at, bytes_.data() + body, size_t(size));
                !r)
                return r;
        }
        // IFF: an odd-sized chunk is followed by a pad byte its size does not count.
        at = body + size_t(size) + size_t(size & 1);
    }
    return {};
}

Expected<void> TdddReader::descChunk(Desc& desc, std::string_view id, size_t offset,
                                     const uint8_t* p, size_t size) {
    auto need = [&](size_t bytes) -> Expected<void> {
        if (size < bytes)
            return fail(id, offset,
                        "has " + std::to_string(size) + " bytes, needs " + std::to_string(bytes));
        return {};
    };
    // A counted array: 16-bit count, then count entries of `entry` bytes.
    auto counted = [&](size_t entry, size_t& count) -> Expected<void> {
        if (auto r = need(2); !r) return r;
        count = be16(p);
        size_t bytes = 2 + count * entry;
        if (size < bytes)
            return fail(id, offset,
                        "count " + std::to_string(count) + " needs " + std::to_string(bytes) +
                            " bytes but the chunk has " + std::to_string(size));
        if (size > bytes)
            warnOnce(out_, "chunk '" + std::string(id) + "' longer than its count needs");
        return {};
    };
    auto colourList = [&](ColourList& list) -> Expected<void> {
        size_t n = 0;
        if (auto r = counted(3, n); !r) return r;
        list.values.resize(n);
        for (size_t i = 0; i < n; ++i) list.values[i] = {p[2 + 3 * i], p[3 + 3 * i], p[4 + 3 * i]};
        list.offset = offset;
        list.present = true;
        return {};
    };

    if (id == "NAME") {
        desc.name = fixedString(p, std::min<size_t>(size, 18));
    } else if (id == "SHP2" || id == "SHAP") {
        if (auto r = need(4); !r) return r;
        desc.shape = be16(p);
        desc.lamp = be16(p + 2);
    } else if (id == "POSI") {
        if (auto r = need(12); !r) return r;
        desc.posi = fractVector(p);
        if (!pivot_) pivot_ = toWorldAxes(desc.posi);
    } else if (id == "AXIS") {
        if (auto r = need(36); !r) return r;
        for (int i = 0; i < 3; ++i) desc.axis[i] = fractVector(p + 12 * i);
    } else if (id == "SIZE") {
        if (auto r = need(12); !r) return r;
        desc.size = fractVector(p);
    } else if (id == "PNTS") {
        size_t n = 0;
        if (auto r = counted(12, n); !r) return r;
        desc.points.resize(n);
        for (size_t i = 0; i < n; ++i) desc.points[i] = fractVector(p + 2 + 12 * i);
    } else if (id == "EDGE") {
        size_t n = 0;
        if (auto r = counted(4, n); !r) return r;
        desc.edges.resize(n);
        for (size_t i = 0; i < n; ++i) desc.edges[i] = {be16(p + 2 + 4 * i), be16(p + 4 + 4 * i)};
        desc.edgeOffset = offset;
    } else if (id == "FACE") {
        size_t n = 0;
        if (auto r = counted(6, n); !r) return r;
        desc.faces.resize(n);
        for (size_t i = 0; i < n; ++i)
            desc.faces[i] = {be16(p + 2 + 6 * i), be16(p + 4 + 6 * i), be16(p + 6 + 6 * i)};
        desc.faceOffset = offset;
    } else if (id == "EFLG") {
        size_t n = 0;
        if (auto r = counted(1, n); !r) return r;
        desc.edgeFlags.assign(p + 2, p + 2 + n);
        desc.eflgOffset = offset;
        desc.hasEflg = true;
    } else if (id == "COLR" || id == "REFL" || id == "TRAN" || id == "SPC1") {
        if (auto r = need(4); !r) return r;
        Rgb c = colourBytes(p);
        (id == "COLR"   ? desc.colr
         : id == "REFL" ? desc.refl
         : id == "TRAN" ? desc.tran
                        : desc.spc1) = c;
    } else if (id == "CLST") {
        return colourList(desc.clst);
    } else if (id == "RLST") {
        return colourList(desc.rlst);
    } else if (id == "TLST") {
        return colourList(desc.tlst);
    } else if (id == "PRP1") {
        if (auto r = need(8); !r) return r;
        std::memcpy(desc.prp1.data(), p, 8);
        desc.hasPrp1 = true;
    } else if (id == "FOGL") {
        if (auto r = need(4); !r) return r;
        desc.fog = fract(p);
    } else if (id == "TXT3" || id == "TXT4") {
        // flags, 5 vectors, 16 parameters, 16 parameter flags, subgroup, lock state; TXT4 has
        // 22 more bytes before the name length.
        const size_t fixed = id == "TXT3" ? 178 : 200;
        if (auto r = need(fixed + 1); !r) return r;
        size_t nameLength = p[fixed];
        if (auto r = need(fixed + 1 + nameLength); !r) return r;
        RawTexture t;
        t.flags = be16(p);
        t.pos = fractVector(p + 2);
        for (int i = 0; i < 3; ++i) t.axis[i] = fractVector(p + 14 + 12 * i);
        t.size = fractVector(p + 50);
        for (int i = 0; i < 16; ++i) t.params[i] = float(fract(p + 62 + 4 * i));
        t.name = fixedString(p + fixed + 1, nameLength);
        desc.textures.push_back(std::move(t));
    } else if (id == "BRS3" || id == "BRS4") {
        // type, wrap flags, 5 vectors, full scale, max sequence, subgroup, lock state.
        const size_t fixed = 104;
        if (auto r = need(fixed + 1); !r) return r;
        size_t nameLength = p[fixed];
        if (auto r = need(fixed + 1 + nameLength); !r) return r;
        RawBrush b;
        b.type = be16(p);
        b.wrap = be16(p + 2);
        b.pos = fractVector(p + 4);
        for (int i = 0; i < 3; ++i) b.axis[i] = fractVector(p + 16 + 12 * i);
        b.size = fractVector(p + 52);
        b.name = fixedString(p + fixed + 1, nameLength);
        desc.brushes.push_back(std::move(b));
    } else if (id == "BRS5") {
        warnOnce(out_, "Imagine 5 brushes (BRS5) are not read; their layout is not known well "
                       "enough");
    } else if (id == "PNT2" || id == "EDG2" || id == "FAC2") {
        return fail(id, offset, "32-bit geometry chunks are not supported");
    } else {
        static constexpr std::string_view kIgnored[] = {
            "BBOX", "STND", "STID", "STDT", "PTH2", "INT1", "ANID", "FOR2",
            "PART", "PTFN", "FGR2", "BBSG", "SBSG", "PRP0", "TOBJ", "DESC"};
        for (std::string_view known : kIgnored)
            if (id == known) return {};
        warnOnce(out_, "unknown TDDD chunk '" + std::string(id) + "' ignored");
    }
    return {};
}

Surface TdddReader::makeSurface(const Desc& desc, const Placer& placer) const {
    Surface s;
    s.name = desc.name.empty() ? "object" + std::to_string(&desc - descs_.data()) : desc.name;
    SurfaceAttributes& a = s.attributes;
    a.diffuse = a.ambient = internalColour(desc.colr);
    a.reflect = internalColour(desc.refl);
    a.specular = internalColour(desc.spc1);
    // Imagine fog objects give the fog colour as COLR; RayStorm's object fog colour is the
    // transparency colour.
    a.transpar = desc.fog > 0 ? internalColour(desc.colr) : internalColour(desc.tran);
    a.foglen = float(desc.fog);
    if (desc.hasPrp1) {
        a.refexp = desc.prp1[1];
        a.refrindex = float(desc.prp1[4]) / 100.0f + 1.0f;
    }
    a.bright = (desc.lamp & 0x8000) != 0;

    for (const RawTexture& raw : desc.textures) {
        TextureRef t;
        t.file = endsWithItx(raw.name) ? raw.name : raw.name + ".itx";
        t.flags = raw.flags;
        t.params = raw.params;
        t.pos = glm::vec3(placer.point(toWorldAxes(raw.pos)));
        t.xAxis = glm::vec3(placer.direction(toWorldAxes(raw.axis[0])));
        t.yAxis = glm::vec3(placer.direction(toWorldAxes(raw.axis[2])));
        t.zAxis = glm::vec3(placer.direction(toWorldAxes(raw.axis[1])));
        t.size = glm::vec3(toWorldAxes(raw.size) * placer.scale());
        s.textures.push_back(std::move(t));
    }
    for (const RawBrush& raw : desc.brushes) {
        BrushRef b;
        b.file = raw.name;
        b.fileType = raw.type;
        b.fileWrapFlags = raw.wrap;
        static constexpr BrushType kTypes[] = {BrushType::Color, BrushType::Reflect,
                                               BrushType::Filter, BrushType::Altitude,
                                               BrushType::Reflection};
        b.type = raw.type < 5 ? kTypes[raw.type] : BrushType::Color;
        bool wrapX = raw.wrap & 1, wrapY = raw.wrap & 2;
        b.wrap = wrapX && wrapY ? BrushWrap::WrapXY
                 : wrapX        ? BrushWrap::WrapX
                 : wrapY        ? BrushWrap::WrapY
                                : BrushWrap::Flat;
        b.repeat = raw.wrap & 8;
        b.mirror = raw.wrap & 16;
        glm::dvec3 x = toWorldAxes(raw.axis[0]), y = toWorldAxes(raw.axis[2]),
                   z = toWorldAxes(raw.axis[1]);
        // Brush positions are relative to the object's axis position.
        glm::dvec3 at = desc.posi + raw.pos;
        glm::dvec3 size = toWorldAxes(raw.size);
        if (b.wrap == BrushWrap::Flat) {
            // Imagine anchors a flat brush at a corner and spans SIZE; RayStorm centres it and
            // spans ±SIZE.
            at += 0.5 * (raw.size.x * raw.axis[0] + raw.size.z * raw.axis[2]);
            size *= 0.5;
        } else {
            auto turn = [](const glm::dvec3& v) { return glm::dvec3(-v.z, v.y, v.x); };
            x = turn(x), y = turn(y), z = turn(z);
        }
        b.pos = glm::vec3(placer.point(toWorldAxes(at)));
        b.xAxis = glm::vec3(placer.direction(x));
        b.yAxis = glm::vec3(placer.direction(y));
        b.zAxis = glm::vec3(placer.direction(z));
        b.size = glm::vec3(size * placer.scale());
        s.brushes.push_back(std::move(b));
    }
    return s;
}

Expected<void> TdddReader::build(const Desc& desc, const Placer& placer) {
    for (const RawBrush& b : desc.brushes) {
        if (b.type > 4) warnOnce(out_, "unknown TDDD brush type read as a colour brush");
        if (b.wrap & 0x20) warnOnce(out_, "TDDD brush 'inverse video' is not supported");
        if (b.wrap & 0x40) warnOnce(out_, "TDDD brush 'genlock' is not supported");
    }
    ObjectNode node;
    node.name = desc.name;
    node.parent = desc.parent;
    node.shape = desc.shape;
    glm::dvec3 axisPos = toWorldAxes(desc.posi);
    node.position = glm::vec3(placer.point(axisPos));
    glm::dvec3 x = toWorldAxes(desc.axis[0]), y = toWorldAxes(desc.axis[2]),
               z = toWorldAxes(desc.axis[1]);
    node.xAxis = glm::vec3(placer.direction(x));
    node.yAxis = glm::vec3(placer.direction(y));
    node.zAxis = glm::vec3(placer.direction(z));
    node.size = glm::vec3(toWorldAxes(desc.size) * placer.scale());

    const uint32_t base = uint32_t(out_.surfaces.size());
    out_.surfaces.push_back(makeSurface(desc, placer));

    if (desc.shape == 0) {
        double radius = std::fabs(desc.size.x * placer.scale().x);
        if (radius > 0)
            out_.spheres.push_back({glm::vec3(placer.point(axisPos)), float(radius), base});
        else
            warnOnce(out_, "sphere '" + desc.name + "' with radius 0 left out");
    } else if (desc.shape == 5) {
        glm::dvec3 n = placer.normal(y);
        if (glm::length(n) == 0) {
            warnOnce(out_, "ground '" + desc.name + "' has no usable y axis; normal +y used");
            n = glm::dvec3(0, 1, 0);
        }
        out_.planes.push_back({glm::vec3(placer.point(axisPos)), glm::vec3(n), base});
    } else if (!desc.faces.empty()) {
        const size_t points = desc.points.size(), edges = desc.edges.size();
        for (size_t i = 0; i < edges; ++i)
            for (int j = 0; j < 2; ++j)
                if (desc.edges[i][j] >= points)
                    return fail("EDGE", desc.edgeOffset,
                                "edge " + std::to_string(i) + " (byte offset " +
                                    std::to_string(desc.edgeOffset + 10 + 4 * i + 2 * j) +
                                    ") uses point " + std::to_string(desc.edges[i][j]) +
                                    " but there are " + std::to_string(points) + " points");
        for (const ColourList* list : {&desc.clst, &desc.rlst, &desc.tlst})
            if (list->present && list->values.size() != desc.faces.size())
                return fail(list == &desc.clst   ? "CLST"
                            : list == &desc.rlst ? "RLST"
                                                 : "TLST",
                            list->offset,
                            "has " + std::to_string(list->values.size()) + " entries for " +
                                std::to_string(desc.faces.size()) + " faces");
        if (desc.hasEflg && desc.edgeFlags.size() != edges)
            return fail("EFLG", desc.eflgOffset,
                        "has " + std::to_string(desc.edgeFlags.size()) + " flags for " +
                            std::to_string(edges) + " edges");

        // Phong is Imagine's default; PRP0 even used nonzero to mean off.
        const bool phong = desc.hasPrp1 ? desc.prp1[6] != 0 : true;
        MeshSource source;
        source.name = desc.name;
        source.points.reserve(points);
        for (const glm::dvec3& p : desc.points)
            source.points.push_back(placer.point(toWorldAxes(p)));
        if (phong && desc.hasEflg)
            for (size_t i = 0; i < edges; ++i)
                if (desc.edgeFlags[i] & 0x80)
                    source.sharpEdges.insert(edgeKey(desc.edges[i][0], desc.edges[i][1]));

        std::map<std::array<uint8_t, 9>, uint32_t> copies;
        source.faces.reserve(desc.faces.size());
        for (size_t f = 0; f < desc.faces.size(); ++f) {
            const auto& face = desc.faces[f];
            const size_t entry = desc.faceOffset + 10 + 6 * f;
            for (int j = 0; j < 3; ++j)
                if (face[j] >= edges)
                    return fail("FACE", desc.faceOffset,
                                "face " + std::to_string(f) + " (byte offset " +
                                    std::to_string(entry + 2 * j) + ") uses edge " +
                                    std::to_string(face[j]) + " but there are " +
                                    std::to_string(edges) + " edges");
            const auto &e0 = desc.edges[face[0]], &e1 = desc.edges[face[1]],
                       &e2 = desc.edges[face[2]];
            // b is the point e0 and e1 share, a the other end of e0, c the other end of e1.
            uint32_t a, b, c;
            if (e0[0] == e1[0] || e0[0] == e1[1]) {
                b = e0[0], a = e0[1];
            } else if (e0[1] == e1[0] || e0[1] == e1[1]) {
                b = e0[1], a = e0[0];
            } else {
                return fail("FACE", desc.faceOffset,
                            "face " + std::to_string(f) + " (byte offset " + std::to_string(entry) +
                                "): edges " + std::to_string(face[0]) + " and " +
                                std::to_string(face[1]) + " share no point");
            }
            c = e1[0] == b ? e1[1] : e1[0];
            bool closes = (e2[0] == a && e2[1] == c) || (e2[0] == c && e2[1] == a);
            if (!closes && a != b && b != c && a != c)
                return fail("FACE", desc.faceOffset,
                            "face " + std::to_string(f) + " (byte offset " + std::to_string(entry) +
                                "): edge " + std::to_string(face[2]) +
                                " does not close the triangle");

            Rgb cl = desc.clst.present ? desc.clst.values[f] : desc.colr;
            Rgb rl = desc.rlst.present ? desc.rlst.values[f] : desc.refl;
            Rgb tl = desc.fog > 0 ? cl : desc.tlst.present ? desc.tlst.values[f] : desc.tran;
            Rgb tranObject = desc.fog > 0 ? desc.colr : desc.tran;
            uint32_t surface = base;
            if (cl != desc.colr || rl != desc.refl || tl != tranObject) {
                std::array<uint8_t, 9> key{cl[0], cl[1], cl[2], rl[0], rl[1],
                                           rl[2], tl[0], tl[1], tl[2]};
                auto [it, inserted] = copies.try_emplace(key, 0u);
                if (inserted) {
                    Surface copy = out_.surfaces[base];
                    copy.name += "#" + std::to_string(copies.size());
                    // CLST sets only the diffuse colour; ambient stays COLR.
                    copy.attributes.diffuse = internalColour(cl);
                    copy.attributes.reflect = internalColour(rl);
                    copy.attributes.transpar = internalColour(tl);
                    it->second = uint32_t(out_.surfaces.size());
                    out_.surfaces.push_back(std::move(copy));
                }
                surface = it->second;
            }
            // (a, b, c) turns counter-clockwise seen from outside in Imagine's right-handed
            // frame; the y/z swap mirrors it, so (a, c, b) keeps the outside.
            source.faces.push_back({{a, c, b}, surface, phong, 0});
        }
        node.mesh = int(out_.meshes.size());
        out_.meshes.push_back(buildMesh(source, SmoothingRule::SharpEdges));
    }
    out_.nodes.push_back(std::move(node));
    return {};
}

} // namespace

Expected<ImportedObject> importTddd(std::span<const uint8_t> bytes, std::string_view fileName,
                                    const Placement& placement) {
    return TdddReader(bytes, fileName, placement).run();
}

} // namespace rs::import
