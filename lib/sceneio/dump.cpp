#include "sceneio/dump.h"

#include "schema/scene_generated.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <flatbuffers/reflection.h>
#include <ostream>
#include <string>
#include <vector>

namespace rs {
extern const std::span<const unsigned char> kSceneSchemaBinary;
}

namespace rs::sceneio {

namespace {

// Receives the walk; the text and JSON forms differ only here.
class Emitter {
  public:
    virtual ~Emitter() = default;
    // `compact`: a struct, printed on one line in the text form.
    virtual void beginObject(const std::string& name, bool compact) = 0;
    virtual void endObject() = 0;
    virtual void beginArray(const std::string& name, size_t size) = 0;
    virtual void endArray() = 0;
    virtual void value(const std::string& name, const std::string& text, bool isString) = 0;
};

std::string quoted(const std::string& s, bool json) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, json ? "\\u%04x" : "\\x%02x", c);
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

class TextEmitter : public Emitter {
  public:
    explicit TextEmitter(std::ostream& out) : out_(out) {}
    void beginObject(const std::string& name, bool compact) override {
        if (compactDepth_ > 0 || compact) {
            separator();
            if (!name.empty()) out_ << name << ": ";
            out_ << "{";
            ++compactDepth_;
            first_ = true;
            return;
        }
        if (name.empty()) return; // the root
        line(name + ":");
        ++indent_;
    }
    void endObject() override {
        if (compactDepth_ > 0) {
            out_ << "}";
            if (--compactDepth_ == 0) out_ << "\n";
            first_ = false;
            return;
        }
        if (indent_ > 0) --indent_;
    }
    void beginArray(const std::string& name, size_t size) override {
        line(name + ": " + std::to_string(size));
        ++indent_;
        index_.push_back(0);
    }
    void endArray() override {
        --indent_;
        index_.pop_back();
    }
    void value(const std::string& name, const std::string& text, bool isString) override {
        std::string v = isString ? quoted(text, false) : text;
        if (compactDepth_ > 0) {
            separator();
            out_ << name << ": " << v;
            return;
        }
        line(name + ": " + v);
    }
    // Array elements are named by their index.
    std::string element() { return "[" + std::to_string(index_.back()++) + "]"; }

  private:
    void line(const std::string& s) { out_ << std::string(indent_ * 2, ' ') << s << '\n'; }
    void separator() {
        if (compactDepth_ == 0) {
            out_ << std::string(indent_ * 2, ' ');
        } else if (!first_) {
            out_ << ", ";
        }
        first_ = false;
    }
    std::ostream& out_;
    int indent_ = 0;
    int compactDepth_ = 0;
    bool first_ = true;
    std::vector<size_t> index_;
};

class JsonEmitter : public Emitter {
  public:
    explicit JsonEmitter(std::ostream& out) : out_(out) {}
    ~JsonEmitter() override { out_ << "\n"; }
    void beginObject(const std::string& name, bool) override { open(name, "{", false); }
    void endObject() override { close("}"); }
    void beginArray(const std::string& name, size_t) override { open(name, "[", true); }
    void endArray() override { close("]"); }
    void value(const std::string& name, const std::string& text, bool isString) override {
        key(name);
        out_ << (isString ? quoted(text, true) : text);
    }

  private:
    struct Frame {
        bool first = true;
        bool array = false;
    };
    void key(const std::string& name) {
        if (frames_.empty()) return;
        if (!frames_.back().first) out_ << ",";
        frames_.back().first = false;
        out_ << "\n" << std::string(frames_.size() * 2, ' ');
        if (!frames_.back().array) out_ << quoted(name, true) << ": ";
    }
    void open(const std::string& name, const char* bracket, bool array) {
        key(name);
        out_ << bracket;
        frames_.push_back({true, array});
    }
    void close(const char* bracket) {
        bool empty = frames_.back().first;
        frames_.pop_back();
        if (!empty) out_ << "\n" << std::string(frames_.size() * 2, ' ');
        out_ << bracket;
    }
    std::ostream& out_;
    std::vector<Frame> frames_;
};

std::string number(double v, bool json) {
    if (!std::isfinite(v)) return json ? "null" : (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

class Walker {
  public:
    Walker(const reflection::Schema& schema, Emitter& out, bool json, TextEmitter* text)
        : schema_(schema), out_(out), json_(json), text_(text) {}

    void table(const std::string& name, const reflection::Object& object,
               const flatbuffers::Table& t) {
        out_.beginObject(name, false);
        for (const reflection::Field* f : ordered(object)) tableField(*f, t);
        out_.endObject();
    }

  private:
    // The schema lists fields by name; the file's own order (field ids) reads better.
    static std::vector<const reflection::Field*> ordered(const reflection::Object& object) {
        std::vector<const reflection::Field*> fields(object.fields()->begin(),
                                                     object.fields()->end());
        std::sort(fields.begin(), fields.end(),
                  [](const reflection::Field* a, const reflection::Field* b) {
                      return a->id() < b->id();
                  });
        return fields;
    }

    std::string elementName() { return text_ ? text_->element() : std::string(); }

    std::string enumName(const reflection::Type& type, int64_t v) const {
        if (type.index() < 0) return std::to_string(v);
        const reflection::Enum* e = schema_.enums()->Get(type.index());
        for (const reflection::EnumVal* ev : *e->values())
            if (ev->value() == v) return ev->name()->str();
        return std::to_string(v);
    }

    void scalar(const std::string& name, reflection::BaseType bt, const reflection::Type& type,
                const uint8_t* p) {
        if (bt == reflection::Float || bt == reflection::Double) {
            out_.value(name, number(flatbuffers::GetAnyValueF(bt, p), json_), false);
        } else if (bt == reflection::Bool) {
            out_.value(name, flatbuffers::GetAnyValueI(bt, p) ? "true" : "false", false);
        } else if (type.index() >= 0 && type.base_type() != reflection::Vector) {
            out_.value(name, enumName(type, flatbuffers::GetAnyValueI(bt, p)), true);
        } else if (bt == reflection::ULong) {
            out_.value(name, std::to_string(flatbuffers::ReadScalar<uint64_t>(p)), false);
        } else {
            out_.value(name, std::to_string(flatbuffers::GetAnyValueI(bt, p)), false);
        }
    }

    void structValue(const std::string& name, const reflection::Object& object, const uint8_t* p) {
        out_.beginObject(name, true);
        for (const reflection::Field* f : ordered(object)) {
            const reflection::Type& type = *f->type();
            const uint8_t* fp = p + f->offset();
            if (type.base_type() == reflection::Obj)
                structValue(f->name()->str(), *schema_.objects()->Get(type.index()), fp);
            else
                scalar(f->name()->str(), type.base_type(), type, fp);
        }
        out_.endObject();
    }

    void tableField(const reflection::Field& f, const flatbuffers::Table& t) {
        const reflection::Type& type = *f.type();
        std::string name = f.name()->str();
        switch (type.base_type()) {
        case reflection::String: {
            const flatbuffers::String* s = flatbuffers::GetFieldS(t, f);
            out_.value(name, s ? s->str() : std::string(), true);
            break;
        }
        case reflection::Obj: {
            const reflection::Object& object = *schema_.objects()->Get(type.index());
            if (object.is_struct()) {
                const uint8_t* p = t.GetStruct<const uint8_t*>(f.offset());
                if (p)
                    structValue(name, object, p);
                else
                    out_.value(name, json_ ? "null" : "(absent)", false);
            } else {
                const flatbuffers::Table* sub = flatbuffers::GetFieldT(t, f);
                if (sub)
                    table(name, object, *sub);
                else
                    out_.value(name, json_ ? "null" : "(absent)", false);
            }
            break;
        }
        case reflection::Vector:
            vector(name, f, t);
            break;
        default: {
            // An absent scalar reads as its default, which is what the program sees.
            if (t.GetAddressOf(f.offset())) {
                scalar(name, type.base_type(), type, t.GetAddressOf(f.offset()));
            } else if (type.base_type() == reflection::Float ||
                       type.base_type() == reflection::Double) {
                out_.value(name, number(f.default_real(), json_), false);
            } else if (type.base_type() == reflection::Bool) {
                out_.value(name, f.default_integer() ? "true" : "false", false);
            } else if (type.index() >= 0) {
                out_.value(name, enumName(type, f.default_integer()), true);
            } else {
                out_.value(name, std::to_string(f.default_integer()), false);
            }
        }
        }
    }

    void vector(const std::string& name, const reflection::Field& f, const flatbuffers::Table& t) {
        const reflection::Type& type = *f.type();
        const flatbuffers::VectorOfAny* v = flatbuffers::GetFieldAnyV(t, f);
        size_t size = v ? v->size() : 0;
        out_.beginArray(name, size);
        reflection::BaseType element = type.element();
        if (element == reflection::Obj) {
            const reflection::Object& object = *schema_.objects()->Get(type.index());
            for (size_t i = 0; i < size; ++i) {
                if (object.is_struct()) {
                    structValue(elementName(), object, v->Data() + i * object.bytesize());
                } else {
                    auto* tables = reinterpret_cast<
                        const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::Table>>*>(v);
                    table(elementName(), object,
                          *tables->Get(static_cast<flatbuffers::uoffset_t>(i)));
                }
            }
        } else if (element == reflection::String) {
            auto* strings = reinterpret_cast<
                const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::String>>*>(v);
            for (size_t i = 0; i < size; ++i)
                out_.value(elementName(),
                           strings->Get(static_cast<flatbuffers::uoffset_t>(i))->str(), true);
        } else {
            size_t width = flatbuffers::GetTypeSize(element);
            for (size_t i = 0; i < size; ++i)
                scalar(elementName(), element, type, v->Data() + i * width);
        }
        out_.endArray();
    }

    const reflection::Schema& schema_;
    Emitter& out_;
    bool json_;
    TextEmitter* text_;
};

// FNV-1a over every field a table reaches: scalars and structs by their bytes, strings and
// vectors of scalars or structs by their contents, tables recursively. Absent fields hash as
// their field id alone, so a default and an absent value differ only where the file differs.
class Digest {
  public:
    explicit Digest(const reflection::Schema& schema) : schema_(schema) {}

    void table(const reflection::Object& object, const flatbuffers::Table& t) {
        for (const reflection::Field* f : *object.fields()) field(*f, t);
    }
    uint64_t value() const { return h_; }

  private:
    void bytes(const void* p, size_t n) {
        const uint8_t* b = static_cast<const uint8_t*>(p);
        for (size_t i = 0; i < n; ++i) h_ = (h_ ^ b[i]) * 0x100000001B3ull;
    }
    void number(uint64_t v) { bytes(&v, sizeof v); }

    void field(const reflection::Field& f, const flatbuffers::Table& t) {
        number(f.id());
        const reflection::Type& type = *f.type();
        const uint8_t* at = t.GetAddressOf(f.offset());
        if (!at) return;
        switch (type.base_type()) {
        case reflection::String: {
            const flatbuffers::String* s = flatbuffers::GetFieldS(t, f);
            number(s->size());
            bytes(s->data(), s->size());
            break;
        }
        case reflection::Obj: {
            const reflection::Object& object = *schema_.objects()->Get(type.index());
            if (object.is_struct())
                bytes(t.GetStruct<const uint8_t*>(f.offset()), object.bytesize());
            else
                table(object, *flatbuffers::GetFieldT(t, f));
            break;
        }
        case reflection::Vector: {
            const flatbuffers::VectorOfAny* v = flatbuffers::GetFieldAnyV(t, f);
            number(v->size());
            if (type.element() == reflection::Obj) {
                const reflection::Object& object = *schema_.objects()->Get(type.index());
                if (object.is_struct()) {
                    bytes(v->Data(), size_t{v->size()} * object.bytesize());
                } else {
                    auto* tables = reinterpret_cast<
                        const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::Table>>*>(v);
                    for (flatbuffers::uoffset_t i = 0; i < tables->size(); ++i)
                        table(object, *tables->Get(i));
                }
            } else if (type.element() == reflection::String) {
                auto* strings = reinterpret_cast<
                    const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::String>>*>(v);
                for (flatbuffers::uoffset_t i = 0; i < strings->size(); ++i) {
                    number(strings->Get(i)->size());
                    bytes(strings->Get(i)->data(), strings->Get(i)->size());
                }
            } else {
                bytes(v->Data(), size_t{v->size()} * flatbuffers::GetTypeSize(type.element()));
            }
            break;
        }
        default:
            bytes(at, flatbuffers::GetTypeSize(type.base_type()));
        }
    }

    const reflection::Schema& schema_;
    uint64_t h_ = 0xCBF29CE484222325ull;
};

const reflection::Object& objectNamed(const reflection::Schema& schema, const char* name) {
    for (const reflection::Object* o : *schema.objects())
        if (o->name()->str() == name) return *o;
    return *schema.root_table();
}

} // namespace

uint64_t jobDigest(std::span<const uint8_t> bytes, uint32_t jobIndex) {
    const reflection::Schema& schema = *reflection::GetSchema(kSceneSchemaBinary.data());
    const fb::SceneFile& file = *fb::GetSceneFile(bytes.data());
    const fb::Job& job = *file.jobs()->Get(jobIndex);
    Digest digest(schema);
    digest.table(objectNamed(schema, "rs.fb.Job"),
                 *reinterpret_cast<const flatbuffers::Table*>(&job));
    digest.table(objectNamed(schema, "rs.fb.Scene"),
                 *reinterpret_cast<const flatbuffers::Table*>(file.scenes()->Get(job.scene())));
    // Pictures are few and shared; the digest takes them all rather than tracing which ones
    // the job's brushes and world name.
    if (file.pictures())
        for (const fb::Picture* p : *file.pictures())
            digest.table(objectNamed(schema, "rs.fb.Picture"),
                         *reinterpret_cast<const flatbuffers::Table*>(p));
    return digest.value();
}

void dump(std::span<const uint8_t> bytes, DumpFormat format, std::ostream& out) {
    const reflection::Schema& schema = *reflection::GetSchema(kSceneSchemaBinary.data());
    const reflection::Object& root = *schema.root_table();
    const flatbuffers::Table& table = *flatbuffers::GetAnyRoot(bytes.data());
    if (format == DumpFormat::Json) {
        JsonEmitter json(out);
        Walker(schema, json, true, nullptr).table("", root, table);
    } else {
        TextEmitter text(out);
        Walker(schema, text, false, &text).table("", root, table);
    }
}

} // namespace rs::sceneio
