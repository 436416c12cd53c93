#include "tddd_writer.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rs::import::test {
namespace {

class Bytes {
  public:
    void u8(uint8_t v) { data.push_back(v); }
    void u16(uint16_t v) { u8(uint8_t(v >> 8)), u8(uint8_t(v)); }
    void u32(uint32_t v) { u16(uint16_t(v >> 16)), u16(uint16_t(v)); }
    void fract(double v) { u32(uint32_t(int32_t(std::lround(v * 65536.0)))); }
    void vec(const glm::dvec3& v) { fract(v.x), fract(v.y), fract(v.z); }
    void rgb(const Rgb& c) { u8(c[0]), u8(c[1]), u8(c[2]); }
    void colour(const Rgb& c) { u8(0), rgb(c); }
    void id(const char* s) { data.insert(data.end(), s, s + 4); }
    void fixedString(const std::string& s, size_t n) {
        for (size_t i = 0; i < n; ++i) u8(i < s.size() ? uint8_t(s[i]) : 0);
    }
    void append(const Bytes& b) { data.insert(data.end(), b.data.begin(), b.data.end()); }
    // A chunk: id, size, body, and the IFF pad byte after an odd body.
    void chunk(const char* name, const Bytes& body) {
        id(name);
        u32(uint32_t(body.data.size()));
        append(body);
        if (body.data.size() & 1) u8(0);
    }
    std::vector<uint8_t> data;
};

void writeObject(Bytes& out, const TdddObject& o) {
    Bytes desc, b;
    auto flush = [&](const char* id) {
        desc.chunk(id, b);
        b = Bytes();
    };
    b.fixedString(o.name, 18), flush("NAME");
    if (o.posi) b.vec(*o.posi), flush("POSI");
    for (const glm::dvec3& a : o.axis) b.vec(a);
    flush("AXIS");
    b.vec(o.size), flush("SIZE");
    b.u16(o.shape), b.u16(o.lamp), flush("SHP2");
    if (!o.points.empty()) {
        b.u16(uint16_t(o.points.size()));
        for (const glm::dvec3& p : o.points) b.vec(p);
        flush("PNTS");
        b.u16(uint16_t(o.edges.size()));
        for (const auto& e : o.edges) b.u16(e[0]), b.u16(e[1]);
        flush("EDGE");
        b.u16(uint16_t(o.faces.size()));
        for (const auto& f : o.faces) b.u16(f[0]), b.u16(f[1]), b.u16(f[2]);
        flush("FACE");
    }
    b.colour(o.colr), flush("COLR");
    b.colour(o.refl), flush("REFL");
    b.colour(o.tran), flush("TRAN");
    b.colour(o.spc1), flush("SPC1");
    const std::pair<const char*, const std::vector<Rgb>*> lists[] = {
        {"CLST", &o.clst}, {"RLST", &o.rlst}, {"TLST", &o.tlst}};
    for (const auto& [id, list] : lists) {
        if (list->empty()) continue;
        b.u16(uint16_t(list->size()));
        for (const Rgb& c : *list) b.rgb(c);
        flush(id);
    }
    if (o.edgeFlags) {
        b.u16(uint16_t(o.edgeFlags->size()));
        for (uint8_t f : *o.edgeFlags) b.u8(f);
        flush("EFLG");
    }
    for (const TdddTexture& t : o.textures) {
        b.u16(t.flags);
        b.vec(t.pos);
        for (const glm::dvec3& a : t.axis) b.vec(a);
        b.vec(t.size);
        for (double p : t.params) b.fract(p);
        for (int i = 0; i < 16; ++i) b.u8(0);
        b.fixedString("", 18), b.fixedString("", 18);
        if (t.imagine4)
            for (int i = 0; i < 22; ++i) b.u8(0);
        b.u8(uint8_t(t.name.size()));
        b.fixedString(t.name, t.name.size());
        // The name pad counted in the size, as the README's writer does.
        if (t.name.size() % 2 == 0) b.u8(0);
        flush(t.imagine4 ? "TXT4" : "TXT3");
    }
    for (const TdddBrush& br : o.brushes) {
        b.u16(br.type), b.u16(br.wrap);
        b.vec(br.pos);
        for (const glm::dvec3& a : br.axis) b.vec(a);
        b.vec(br.size);
        b.u16(255), b.u16(1);
        b.fixedString("", 18), b.fixedString("", 18);
        b.u8(uint8_t(br.name.size()));
        b.fixedString(br.name, br.name.size());
        if (br.name.size() % 2 == 0) b.u8(0);
        flush("BRS4");
    }
    b.fract(o.fog), flush("FOGL");
    for (uint8_t v : o.prp1) b.u8(v);
    flush("PRP1");
    out.chunk("DESC", desc);
    for (const TdddObject& child : o.children) writeObject(out, child);
    out.chunk("TOBJ", Bytes());
}

} // namespace

uint16_t edgeIndex(const TdddObject& object, uint16_t a, uint16_t b) {
    for (size_t i = 0; i < object.edges.size(); ++i) {
        const auto& e = object.edges[i];
        if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a)) return uint16_t(i);
    }
    throw std::logic_error("no such edge");
}

void setTriangles(TdddObject& object, const std::vector<std::array<uint16_t, 3>>& triangles) {
    object.edges.clear();
    object.faces.clear();
    auto edge = [&](uint16_t a, uint16_t b) -> uint16_t {
        for (size_t i = 0; i < object.edges.size(); ++i) {
            const auto& e = object.edges[i];
            if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a)) return uint16_t(i);
        }
        // Alternate the stored direction: the reader must not take the winding from it.
        if (object.edges.size() % 2) std::swap(a, b);
        object.edges.push_back({a, b});
        return uint16_t(object.edges.size() - 1);
    };
    for (const auto& t : triangles)
        object.faces.push_back({edge(t[0], t[1]), edge(t[1], t[2]), edge(t[2], t[0])});
}

std::vector<uint8_t> writeTddd(const std::vector<TdddObject>& topLevel) {
    Bytes obj;
    for (const TdddObject& o : topLevel) writeObject(obj, o);
    Bytes form;
    form.id("TDDD");
    form.chunk("OBJ ", obj);
    Bytes file;
    file.chunk("FORM", form);
    return file.data;
}

} // namespace rs::import::test
