// The vocabulary (schema/vocabulary.h) and scene.fbs describe the same attributes: every one is a
// field of the schema's table under the same name and type, and the schema's defaults are the
// vocabulary's, so a file that omits a field at its default reads back the vocabulary's value.
#include "schema/vocabulary.h"

#include <flatbuffers/reflection.h>
#include <gtest/gtest.h>
#include <span>
#include <string>

namespace rs {
extern const std::span<const unsigned char> kSceneSchemaBinary;
namespace {

const reflection::Field* field(const char* table, const char* name) {
    const reflection::Schema& schema = *reflection::GetSchema(kSceneSchemaBinary.data());
    const reflection::Object* object = schema.objects()->LookupByKey(table);
    if (!object) return nullptr;
    return object->fields()->LookupByKey(name);
}

TEST(Vocabulary, SurfaceAttributesAreTheSchemasFields) {
    size_t checked = 0;
#define RS_CHECK_COLOUR(member, keyword, value)                                                    \
    {                                                                                              \
        const reflection::Field* f = field("rs.fb.Surface", #member);                              \
        ASSERT_NE(f, nullptr) << #member;                                                          \
        EXPECT_EQ(f->type()->base_type(), reflection::Obj) << #member;                             \
        ++checked;                                                                                 \
    }
    RS_SURFACE_COLOURS(RS_CHECK_COLOUR)
#undef RS_CHECK_COLOUR
#define RS_CHECK_NUMBER(member, keyword, value, lowest, inclusive)                                 \
    {                                                                                              \
        const reflection::Field* f = field("rs.fb.Surface", #member);                              \
        ASSERT_NE(f, nullptr) << #member;                                                          \
        EXPECT_EQ(f->type()->base_type(), reflection::Float) << #member;                           \
        EXPECT_EQ(f->default_real(), double(value)) << #member;                                    \
        EXPECT_TRUE(vocabulary::withinLimit(value, lowest, inclusive)) << #member;                 \
        ++checked;                                                                                 \
    }
    RS_SURFACE_NUMBERS(RS_CHECK_NUMBER)
#undef RS_CHECK_NUMBER
#define RS_CHECK_SWITCH(member, keyword, value)                                                    \
    {                                                                                              \
        const reflection::Field* f = field("rs.fb.Surface", #member);                              \
        ASSERT_NE(f, nullptr) << #member;                                                          \
        EXPECT_EQ(f->type()->base_type(), reflection::Bool) << #member;                            \
        EXPECT_EQ(f->default_integer() != 0, value) << #member;                                    \
        ++checked;                                                                                 \
    }
    RS_SURFACE_SWITCHES(RS_CHECK_SWITCH)
#undef RS_CHECK_SWITCH
    EXPECT_EQ(checked, 13u);
    // The field lookup itself finds nothing that is not there.
    EXPECT_EQ(field("rs.fb.Surface", "no_such_attribute"), nullptr);
}

} // namespace
} // namespace rs
