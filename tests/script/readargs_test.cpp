#include "base/error_codes.h"
#include "script/plain.h"
#include "script/readargs.h"

#include <gtest/gtest.h>

namespace rs {
namespace {

std::vector<ArgItem> items(std::string_view text) {
    auto r = splitItems(text);
    EXPECT_TRUE(std::holds_alternative<std::vector<ArgItem>>(r)) << text;
    if (auto* v = std::get_if<std::vector<ArgItem>>(&r)) return *v;
    return {};
}

std::vector<std::string> texts(std::string_view text) {
    std::vector<std::string> out;
    for (const ArgItem& i : items(text)) out.push_back(i.text);
    return out;
}

ArgError splitError(std::string_view text) {
    auto r = splitItems(text);
    EXPECT_TRUE(std::holds_alternative<ArgError>(r)) << text;
    if (auto* e = std::get_if<ArgError>(&r)) return *e;
    return {};
}

TEST(SplitItems, BlanksSeparateAndOffsetsPointAtItems) {
    auto v = items("  SPHERE  s\t<1,2,3> 4 ");
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0].text, "SPHERE");
    EXPECT_EQ(v[0].offset, 2u);
    EXPECT_EQ(v[1].offset, 10u);
    EXPECT_EQ(v[2].text, "<1,2,3>");
    EXPECT_EQ(v[2].offset, 12u);
    EXPECT_EQ(v[2].length, 7u);
    EXPECT_EQ(v[3].text, "4");
}

TEST(SplitItems, QuotesAndEscapes) {
    auto v = items(R"(SAVEPIC "my picture.png" "say *"hi*" ** end")");
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[1].text, "my picture.png");
    EXPECT_TRUE(v[1].quoted);
    EXPECT_EQ(v[2].text, "say \"hi\" * end");
    EXPECT_EQ(v[2].length, 19u);
}

TEST(SplitItems, VectorsAndColoursMayHoldBlanks) {
    EXPECT_EQ(texts("SPHERE s < 1, 2, 3 > 4"),
              (std::vector<std::string>{"SPHERE", "s", "< 1, 2, 3 >", "4"}));
    EXPECT_EQ(texts("DIFFUSE [ 1, 2, 3 ]"), (std::vector<std::string>{"DIFFUSE", "[ 1, 2, 3 ]"}));
    EXPECT_EQ(texts("X POS=<1, 2, 3> Y"), (std::vector<std::string>{"X", "POS=<1, 2, 3>", "Y"}));
    EXPECT_EQ(texts(R"(X NAME="a b" Y)"), (std::vector<std::string>{"X", "NAME=a b", "Y"}));
}

TEST(SplitItems, UnterminatedItemsAreErrors) {
    EXPECT_EQ(splitError(R"(SAVEPIC "abc)").code, err::kSyntax);
    ArgError v = splitError("SPHERE s <1,2,3 4");
    EXPECT_EQ(v.code, err::kVector);
    EXPECT_EQ(v.offset, 9u);
    EXPECT_EQ(splitError("DIFFUSE [1,2,3").code, err::kColor);
}

TEST(Template, Flags) {
    Template t = parseTemplate("POS/A,COLOR,SIZE,SHADOW/S,EDGES/N,POINTS/M/A");
    ASSERT_EQ(t.size(), 6u);
    EXPECT_TRUE(t[0].required);
    EXPECT_EQ(t[0].kind, ArgKind::Value);
    EXPECT_FALSE(t[1].required);
    EXPECT_EQ(t[3].kind, ArgKind::Switch);
    EXPECT_EQ(t[4].kind, ArgKind::Number);
    EXPECT_EQ(t[5].kind, ArgKind::Multiple);
    EXPECT_TRUE(t[5].required);
}

struct Matched {
    std::optional<Arguments> args;
    ArgError error;
};

Matched match(const Template& t, std::string_view line) {
    auto v = items(line);
    auto r = matchTemplate(t, v, static_cast<uint32_t>(line.size()));
    if (auto* e = std::get_if<ArgError>(&r)) return {std::nullopt, *e};
    return {std::get<Arguments>(r), {}};
}

const Template kLight = parseTemplate("POS/A,COLOR,SIZE,SHADOW/S,ACTOR,FALLOFF");

TEST(Match, PositionalInTemplateOrder) {
    auto m = match(kLight, "<1,2,3> [255,0,0] 2.5 SHADOW");
    ASSERT_TRUE(m.args) << m.error.message;
    EXPECT_EQ(m.args->item("POS")->text, "<1,2,3>");
    EXPECT_EQ(m.args->item("COLOR")->text, "[255,0,0]");
    EXPECT_EQ(m.args->item("SIZE")->text, "2.5");
    EXPECT_TRUE(m.args->flag("SHADOW"));
    EXPECT_FALSE(m.args->has("ACTOR"));
}

TEST(Match, KeywordsAnywhereAndCaseInsensitive) {
    auto m = match(kLight, "falloff 30 <1,2,3> shadow SIZE=4 [1,2,3]");
    ASSERT_TRUE(m.args) << m.error.message;
    EXPECT_EQ(m.args->item("FALLOFF")->text, "30");
    EXPECT_EQ(m.args->item("POS")->text, "<1,2,3>");
    EXPECT_EQ(m.args->item("SIZE")->text, "4");
    // The positional colour fills COLOR, the first argument not yet given.
    EXPECT_EQ(m.args->item("COLOR")->text, "[1,2,3]");
    EXPECT_TRUE(m.args->flag("SHADOW"));
}

TEST(Match, QuotedKeywordIsAValue) {
    Template t = parseTemplate("NAME/A,FORMAT");
    auto m = match(t, R"("FORMAT" PNG)");
    ASSERT_TRUE(m.args) << m.error.message;
    EXPECT_EQ(m.args->item("NAME")->text, "FORMAT");
    EXPECT_EQ(m.args->item("FORMAT")->text, "PNG");
}

TEST(Match, MultipleTakesTheRest) {
    Template t = parseTemplate("SURF/A,POINTS/M/A,POS");
    auto m = match(t, "s <1,2> <3,4> <5,6> POS=<0,0,0>");
    ASSERT_TRUE(m.args) << m.error.message;
    EXPECT_EQ(m.args->multiple().size(), 3u);
    EXPECT_EQ(m.args->item("POS")->text, "<0,0,0>");
}

TEST(Match, Errors) {
    EXPECT_EQ(match(kLight, "").error.message, "missing required argument POS");
    auto tooMany = match(kLight, "<1,2,3> [1,1,1] 1 a 2 3");
    EXPECT_EQ(tooMany.error.code, err::kSyntax);
    EXPECT_EQ(tooMany.error.offset, 22u);
    EXPECT_EQ(match(kLight, "<1,2,3> SIZE").error.message, "keyword SIZE needs a value");
    EXPECT_EQ(match(kLight, "<1,2,3> SHADOW=1").error.message, "switch SHADOW takes no value");
    EXPECT_EQ(match(kLight, "<1,2,3> SIZE=").error.message, "keyword SIZE needs a value");
}

TEST(Values, Typed) {
    Template t = parseTemplate("A,B,C,D,E");
    auto m = match(t, "<1,-2.5,3e2> [255,-10,300] 7 -3.25 [127.9,0,1]");
    ASSERT_TRUE(m.args);
    glm::vec3 v;
    EXPECT_FALSE(m.args->vector("A", v));
    EXPECT_EQ(v, glm::vec3(1, -2.5f, 300));
    EXPECT_FALSE(m.args->color("B", v));
    EXPECT_EQ(v, glm::vec3(1.0f, -10 / 255.0f, 300 / 255.0f));
    int64_t n;
    EXPECT_FALSE(m.args->integer("C", n));
    EXPECT_EQ(n, 7);
    float f;
    EXPECT_FALSE(m.args->real("D", f));
    EXPECT_EQ(f, -3.25f);
    // Colour components are integers; RayStorm read 127.9 as 127.
    EXPECT_FALSE(m.args->color("E", v));
    EXPECT_EQ(v.r, 127 / 255.0f);
    EXPECT_FALSE(m.args->color("A", v)) << "the PC version's <r,g,b> colours";
}

TEST(Values, BadFormats) {
    Template t = parseTemplate("A,B,C,D,E,F");
    auto m = match(t, "<1,2> [1,2,x] 1.5 abc <1,2,3,4> 0x10");
    ASSERT_TRUE(m.args);
    glm::vec3 v;
    EXPECT_EQ(m.args->vector("A", v)->code, err::kVector);
    EXPECT_EQ(m.args->color("B", v)->code, err::kColor);
    int64_t n;
    EXPECT_EQ(m.args->integer("C", n)->code, err::kSyntax);
    float f;
    EXPECT_EQ(m.args->real("D", f)->code, err::kSyntax);
    EXPECT_EQ(m.args->vector("E", v)->code, err::kVector);
    EXPECT_EQ(m.args->real("F", f)->code, err::kSyntax);
}

TEST(Numbers, RealFormats) {
    float f;
    for (const char* ok : {"1", "-1", "+2.5", ".5", "5.", "1e3", "1E-3", "-0"})
        EXPECT_TRUE(parseReal(ok, f)) << ok;
    for (const char* bad : {"", ".", "e3", "1e", "inf", "nan", "0x1", "1.2.3", "1,5", "1e99"})
        EXPECT_FALSE(parseReal(bad, f)) << bad;
}

TEST(PlainLines, Comments) {
    EXPECT_EQ(commandText("SPHERE s <0,0,0> 1 // a ball"), "SPHERE s <0,0,0> 1");
    EXPECT_EQ(commandText("// only a comment"), "");
    EXPECT_EQ(commandText("   "), "");
    EXPECT_EQ(commandText(R"(SAVEPIC "a // b.png")"), R"(SAVEPIC "a // b.png")");
    EXPECT_EQ(commandText("SAVEPIC dir//b.png"), "SAVEPIC dir//b.png") << "// inside an item";
}

} // namespace
} // namespace rs
