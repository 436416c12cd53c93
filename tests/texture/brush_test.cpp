#include "texture/brush.h"

#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace rs::texture {
namespace {

constexpr double kTolerance = 1e-6;

struct Image {
    unsigned width, height, channels;
    std::vector<std::uint8_t> pixels;
    BrushImageView view() const { return {width, height, channels, pixels.data()}; }
    glm::dvec3 colour(unsigned x, unsigned y) const {
        const std::uint8_t* p = &pixels[(y * width + x) * channels];
        return glm::dvec3(p[0], p[1], p[2]) / 255.0;
    }
};

// Every pixel distinct: red = 20·x + 10, green = 30·y + 5, blue = 7·(x + y).
Image distinctImage(unsigned width, unsigned height) {
    Image image{width, height, 3, {}};
    for (unsigned y = 0; y < height; ++y)
        for (unsigned x = 0; x < width; ++x) {
            image.pixels.push_back(static_cast<std::uint8_t>(20 * x + 10));
            image.pixels.push_back(static_cast<std::uint8_t>(30 * y + 5));
            image.pixels.push_back(static_cast<std::uint8_t>(7 * (x + y)));
        }
    return image;
}

Brush makeBrush(BrushWrap wrap, glm::vec3 pos, glm::vec3 size, bool repeat = false,
                bool mirror = false) {
    Brush brush;
    brush.wrap = wrap;
    brush.axes = axesFromAlign(pos, {0, 0, 0}, size);
    brush.repeat = repeat;
    brush.mirror = mirror;
    return brush;
}

void expectUV(std::optional<glm::dvec2> uv, double u, double v, const char* where) {
    ASSERT_TRUE(uv) << where;
    EXPECT_NEAR(uv->x, u, kTolerance) << where;
    EXPECT_NEAR(uv->y, v, kTolerance) << where;
}

void expectNear(const glm::vec3& actual, const glm::dvec3& expected, const char* what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], kTolerance) << what << "[" << i << "]";
}

Patch surface() {
    Patch patch;
    patch.normal = {0, 0, 1};
    patch.diffuse = {0.8f, 0.6f, 0.4f};
    patch.reflect = {0.1f, 0.1f, 0.1f};
    patch.transpar = {0.2f, 0.2f, 0.2f};
    patch.specular = {0.3f, 0.3f, 0.3f};
    patch.difftrans = {0.4f, 0.4f, 0.4f};
    return patch;
}

TEST(BrushNames, TypesAndWraps) {
    EXPECT_EQ(brushTypeFromName("COLOR"), BrushType::Color);
    EXPECT_EQ(brushTypeFromName("color"), BrushType::Color);
    EXPECT_EQ(brushTypeFromName("Reflect"), BrushType::Reflect);
    EXPECT_EQ(brushTypeFromName("FILTER"), BrushType::Filter);
    EXPECT_EQ(brushTypeFromName("altitude"), BrushType::Altitude);
    EXPECT_EQ(brushTypeFromName("SPECULAR"), BrushType::Specular);
    EXPECT_FALSE(brushTypeFromName("COLOUR"));
    EXPECT_FALSE(brushTypeFromName("REFLECTION"));
    EXPECT_FALSE(brushTypeFromName("COLOR,"));
    EXPECT_FALSE(brushTypeFromName(""));
    EXPECT_EQ(brushWrapFromName("FLAT"), BrushWrap::Flat);
    EXPECT_EQ(brushWrapFromName("wrapx"), BrushWrap::WrapX);
    EXPECT_EQ(brushWrapFromName("WrapY"), BrushWrap::WrapY);
    EXPECT_EQ(brushWrapFromName("WRAPXY"), BrushWrap::WrapXY);
    EXPECT_FALSE(brushWrapFromName("WRAP"));
    EXPECT_FALSE(brushWrapFromName("WRAPZ"));
}

TEST(FlatBrush, CornersAndCentreMapToTheImageCornersAndCentre) {
    // Image over [−s.x, s.x]×[−s.y, s.y] around POS, top at +y, left edge at −x.
    Brush brush = makeBrush(BrushWrap::Flat, {1, 2, 3}, {2, 1, 0.5f});
    expectUV(brushCoordinates(brush, {-1, 3, 3}), 0, 0, "top left");
    expectUV(brushCoordinates(brush, {3, 3, 3}), 1, 0, "top right");
    expectUV(brushCoordinates(brush, {-1, 1, 3}), 0, 1, "bottom left");
    expectUV(brushCoordinates(brush, {3, 1, 3}), 1, 1, "bottom right");
    expectUV(brushCoordinates(brush, {1, 2, 3}), 0.5, 0.5, "centre");
    expectUV(brushCoordinates(brush, {2, 2.25f, 3.5f}), 0.75, 0.375, "inside, at |q.z| = s.z");

    Image image = distinctImage(4, 2);
    auto sampleAt = [&](glm::vec3 hit) {
        auto uv = brushCoordinates(brush, hit);
        EXPECT_TRUE(uv);
        return sampleBrush(image.view(), pixelPosition(*uv, 4, 2), false);
    };
    expectNear(sampleAt({-1, 3, 3}), image.colour(0, 0), "top left pixel");
    expectNear(sampleAt({3, 1, 3}), image.colour(3, 1), "bottom right pixel (U = V = 1 guard)");
    expectNear(sampleAt({1, 2, 3}), image.colour(2, 1), "centre pixel");
    expectNear(sampleAt({-0.5f, 2.5f, 3}), image.colour(0, 0), "pixel (0, 0) centre");
    expectNear(sampleAt({2.5f, 1.5f, 3}), image.colour(3, 1), "pixel (3, 1) centre");
}

TEST(FlatBrush, OutsideTheBoxDoesNotApply) {
    Brush brush = makeBrush(BrushWrap::Flat, {1, 2, 3}, {2, 1, 0.5f});
    EXPECT_FALSE(brushCoordinates(brush, {3.01f, 2, 3}));
    EXPECT_FALSE(brushCoordinates(brush, {-1.01f, 2, 3}));
    EXPECT_FALSE(brushCoordinates(brush, {1, 3.01f, 3}));
    EXPECT_FALSE(brushCoordinates(brush, {1, 2, 3.51f}));
    EXPECT_FALSE(brushCoordinates(brush, {1, 2, 2.49f}));

    Image image = distinctImage(4, 2);
    Patch patch = surface();
    applyBrush(brush, image.view(), {5, 5, 5}, patch);
    EXPECT_EQ(patch.diffuse, surface().diffuse);
}

TEST(FlatBrush, FollowsTheBrushAxes) {
    // ALIGN <0,0,90>: brush x̂ is world y, ŷ is world −x.
    Brush brush;
    brush.wrap = BrushWrap::Flat;
    brush.axes = axesFromAlign({0, 0, 0}, {0, 0, 90}, {1, 1, 1});
    expectUV(brushCoordinates(brush, {-1, -1, 0}), 0, 0, "q = (−1, 1): top left");
    expectUV(brushCoordinates(brush, {0, 1, 0}), 1, 0.5, "q = (1, 0): right edge");
}

TEST(FlatBrush, RepeatTilesAreSizeWideAndAnchoredAtPos) {
    Brush brush = makeBrush(BrushWrap::Flat, {1, 0, 0}, {2, 4, 1}, true);
    // U = frac(q.x/s.x), V = 1 − frac(q.y/s.y); no box test, z unlimited.
    expectUV(brushCoordinates(brush, {1.5f, 1, 0}), 0.25, 0.75, "tile (0,0)");
    expectUV(brushCoordinates(brush, {3.5f, 5, 100}), 0.25, 0.75, "tile (1,1)");
    expectUV(brushCoordinates(brush, {-0.5f, -3, -7}), 0.25, 0.75, "tile (−1,−1)");
    expectUV(brushCoordinates(brush, {1, 0, 0}), 0, 1, "POS is a tile corner");
    expectUV(brushCoordinates(brush, {2, 2, 0}), 0.5, 0.5, "tile centre");
    // At a tile's right edge the next tile starts at U = 0 again.
    expectUV(brushCoordinates(brush, {2.999f, 0.001f, 0}), 0.9995, 1 - 0.00025, "just before");
    expectUV(brushCoordinates(brush, {3.001f, 0.001f, 0}), 0.0005, 1 - 0.00025, "just after");
}

TEST(FlatBrush, RepeatMirrorFlipsAlternateTiles) {
    Brush brush = makeBrush(BrushWrap::Flat, {0, 0, 0}, {1, 1, 1}, true, true);
    // u₀ = frac in even tiles, 1 − frac in odd; U = 1 − u₀ (likewise V = v₀).
    expectUV(brushCoordinates(brush, {0.25f, 0.25f, 0}), 0.75, 0.25, "tile (0,0)");
    expectUV(brushCoordinates(brush, {1.25f, 0.25f, 0}), 0.25, 0.25, "tile (1,0)");
    expectUV(brushCoordinates(brush, {0.25f, 1.25f, 0}), 0.75, 0.75, "tile (0,1)");
    expectUV(brushCoordinates(brush, {-0.75f, -0.75f, 0}), 0.25, 0.75, "tile (−1,−1)");
    expectUV(brushCoordinates(brush, {2.25f, 2.25f, 0}), 0.75, 0.25, "tile (2,2)");
    // Mirroring makes the borders continuous.
    for (float edge : {1.0f, 2.0f, -1.0f}) {
        auto before = brushCoordinates(brush, {edge - 0.001f, 0.5f, 0});
        auto after = brushCoordinates(brush, {edge + 0.001f, 0.5f, 0});
        ASSERT_TRUE(before && after);
        EXPECT_NEAR(before->x, after->x, 1e-5) << edge;
    }
}

TEST(WrapYBrush, AnglesAndHeights) {
    Brush brush = makeBrush(BrushWrap::WrapY, {0, 1, 0}, {2, 4, 2});
    // Seam on +x; going round through −z, −x, +z.
    expectUV(brushCoordinates(brush, {1, 3, 0}), 1.0, 0.5, "0°, +x");
    expectUV(brushCoordinates(brush, {0, 3, -1}), 0.75, 0.5, "90°, −z");
    expectUV(brushCoordinates(brush, {-1, 3, 0}), 0.5, 0.5, "180°, −x");
    expectUV(brushCoordinates(brush, {0, 3, 1}), 0.25, 0.5, "270°, +z");
    expectUV(brushCoordinates(brush, {1, 3, 1}), 0.125, 0.5, "315°");
    expectUV(brushCoordinates(brush, {1, 3, 1e-6f}), 0.0, 0.5, "just past the seam");
    // Heights: bottom of the image at POS, top one axis length up.
    expectUV(brushCoordinates(brush, {-1, 1, 0}), 0.5, 1.0, "q.y = 0");
    expectUV(brushCoordinates(brush, {-1, 5, 0}), 0.5, 0.0, "q.y = s.y");
    expectUV(brushCoordinates(brush, {-1, 2, 0}), 0.5, 0.75, "q.y = s.y/4");
    // Radius does not matter, only the angle.
    expectUV(brushCoordinates(brush, {0, 3, -0.1f}), 0.75, 0.5, "small radius");
    EXPECT_FALSE(brushCoordinates(brush, {0, 0.9f, 1}));
    EXPECT_FALSE(brushCoordinates(brush, {0, 5.1f, 1}));
    EXPECT_FALSE(brushCoordinates(brush, {2.1f, 3, 0}));
    EXPECT_FALSE(brushCoordinates(brush, {0, 3, -2.1f}));
    // On the axis itself the angle is undefined: u₀ = 0.5.
    expectUV(brushCoordinates(brush, {0, 3, 0}), 0.5, 0.5, "on the axis");
}

TEST(WrapYBrush, RepeatAndMirrorBands) {
    Brush repeat = makeBrush(BrushWrap::WrapY, {0, 0, 0}, {1, 2, 1}, true);
    expectUV(brushCoordinates(repeat, {-1, 0.5f, 0}), 0.5, 0.75, "band 0");
    expectUV(brushCoordinates(repeat, {-1, 2.5f, 0}), 0.5, 0.75, "band 1");
    expectUV(brushCoordinates(repeat, {-1, -1.5f, 0}), 0.5, 0.75, "band −1");
    EXPECT_FALSE(brushCoordinates(repeat, {1.5f, 0.5f, 0}));

    Brush mirror = makeBrush(BrushWrap::WrapY, {0, 0, 0}, {1, 2, 1}, true, true);
    // v₀ = frac in even bands (flipped relative to plain REPEAT), 1 − frac in odd.
    expectUV(brushCoordinates(mirror, {-1, 0.5f, 0}), 0.5, 0.25, "band 0");
    expectUV(brushCoordinates(mirror, {-1, 2.5f, 0}), 0.5, 0.75, "band 1");
    expectUV(brushCoordinates(mirror, {-1, -1.5f, 0}), 0.5, 0.75, "band −1");
    expectUV(brushCoordinates(mirror, {-1, 4.5f, 0}), 0.5, 0.25, "band 2");
}

TEST(WrapXBrush, IsWrapYAroundTheXAxis) {
    Brush brush = makeBrush(BrushWrap::WrapX, {0, 0, 0}, {4, 2, 2});
    // Height along x, angle from (q.y, q.z) with the seam on +y.
    expectUV(brushCoordinates(brush, {1, 1, 0}), 1.0, 0.75, "0°, +y");
    expectUV(brushCoordinates(brush, {2, 0, -1}), 0.75, 0.5, "90°, −z");
    expectUV(brushCoordinates(brush, {3, -1, 0}), 0.5, 0.25, "180°, −y");
    expectUV(brushCoordinates(brush, {4, 0, 1}), 0.25, 0.0, "270°, +z");
    EXPECT_FALSE(brushCoordinates(brush, {-0.1f, 1, 0}));
    EXPECT_FALSE(brushCoordinates(brush, {2, 2.1f, 0}));
}

TEST(WrapXYBrush, PolesAndEquator) {
    Brush brush = makeBrush(BrushWrap::WrapXY, {1, 1, 1}, {0.1f, 0.1f, 0.1f});
    expectUV(brushCoordinates(brush, {1, 3, 1}), 1.0, 0.0, "north pole");
    expectUV(brushCoordinates(brush, {1, -1, 1}), 1.0, 1.0, "south pole");
    expectUV(brushCoordinates(brush, {3, 1, 1}), 1.0, 0.5, "equator +x");
    expectUV(brushCoordinates(brush, {1, 1, -1}), 0.75, 0.5, "equator −z");
    expectUV(brushCoordinates(brush, {-1, 1, 1}), 0.5, 0.5, "equator −x");
    expectUV(brushCoordinates(brush, {1, 1, 3}), 0.25, 0.5, "equator +z");
    // 45° north on the −x meridian: v₀ = 1/4.
    expectUV(brushCoordinates(brush, {0, 2, 1}), 0.5, 0.25, "latitude 45°");
    expectUV(brushCoordinates(brush, {1, 0, 0}), 0.75, 0.75, "latitude −45° on the −z meridian");
}

TEST(WrapXYBrush, InsideTheAxisBoxDoesNotApply) {
    Brush brush = makeBrush(BrushWrap::WrapXY, {0, 0, 0}, {0.1f, 0.1f, 0.1f});
    EXPECT_FALSE(brushCoordinates(brush, {0, 0, 0}));
    EXPECT_FALSE(brushCoordinates(brush, {0.05f, -0.05f, 0.09f}));
    // Outside along one axis is enough.
    EXPECT_TRUE(brushCoordinates(brush, {0.05f, 0.2f, 0}));
    EXPECT_TRUE(brushCoordinates(brush, {0, 0, -0.11f}));
}

TEST(MappingCoordinates, RepeatMirrorAndRange) {
    expectUV(brushCoordinatesFromMapping({0.25, 0.75}, false, false), 0.75, 0.75, "inside");
    EXPECT_FALSE(brushCoordinatesFromMapping({1.25, 0.5}, false, false));
    EXPECT_FALSE(brushCoordinatesFromMapping({0.5, -0.1}, false, false));
    expectUV(brushCoordinatesFromMapping({1.25, -0.25}, true, false), 0.75, 0.75, "repeat");
    expectUV(brushCoordinatesFromMapping({1.25, 2.25}, true, true), 0.25, 0.25, "mirror odd, even");
}

TEST(PixelPositionTest, ColumnsRowsFractionsAndTheFarEdge) {
    PixelPosition a = pixelPosition({0.3, 0.55}, 10, 4);
    EXPECT_EQ(a.x, 3u);
    EXPECT_EQ(a.y, 2u);
    EXPECT_NEAR(a.fx, 0.0, 1e-9);
    EXPECT_NEAR(a.fy, 0.2, 1e-9);
    PixelPosition edge = pixelPosition({1.0, 1.0}, 10, 4);
    EXPECT_EQ(edge.x, 9u);
    EXPECT_EQ(edge.y, 3u);
    EXPECT_EQ(edge.fx, 1.0);
    EXPECT_EQ(edge.fy, 1.0);
    PixelPosition origin = pixelPosition({0.0, 0.0}, 10, 4);
    EXPECT_EQ(origin.x, 0u);
    EXPECT_EQ(origin.y, 0u);
    PixelPosition empty = pixelPosition({0.5, 0.5}, 0, 0);
    EXPECT_EQ(empty.x, 0u);
}

TEST(SoftBrush, BilinearWithWrapAroundNeighbours) {
    Image image = distinctImage(3, 2);
    BrushImageView view = image.view();
    // Inside: a plain bilinear blend.
    PixelPosition mid{0, 0, 0.25, 0.5};
    glm::dvec3 expected = 0.75 * 0.5 * image.colour(0, 0) + 0.25 * 0.5 * image.colour(1, 0) +
                          0.75 * 0.5 * image.colour(0, 1) + 0.25 * 0.5 * image.colour(1, 1);
    expectNear(sampleBrush(view, mid, true), expected, "inside");
    // Right border: X + 1 wraps to column 0.
    PixelPosition right{2, 0, 0.5, 0.0};
    expectNear(sampleBrush(view, right, true), 0.5 * image.colour(2, 0) + 0.5 * image.colour(0, 0),
               "right border");
    // Bottom border: Y + 1 wraps to row 0; the corner uses (0, 0).
    PixelPosition corner{2, 1, 0.5, 0.5};
    expectNear(
        sampleBrush(view, corner, true),
        0.25 * (image.colour(2, 1) + image.colour(0, 1) + image.colour(2, 0) + image.colour(0, 0)),
        "corner");
    // Without SOFT the pixel itself.
    expectNear(sampleBrush(view, corner, false), image.colour(2, 1), "hard");
    // U = 1 exactly: last column for a plain lookup, the wrapped neighbour for SOFT.
    PixelPosition far = pixelPosition({1.0, 0.0}, 3, 2);
    expectNear(sampleBrush(view, far, false), image.colour(2, 0), "far edge hard");
    expectNear(sampleBrush(view, far, true), image.colour(0, 0), "far edge soft");
}

TEST(SoftBrush, ThroughApplyBrushAtAFlatRepeatBorder) {
    Image image = distinctImage(4, 4);
    Brush brush = makeBrush(BrushWrap::Flat, {0, 0, 0}, {1, 1, 1}, true);
    brush.soft = true;
    // U = 0.96875 is X = 3 with fx = 0.875, so the wrapped column 0 weighs 0.875;
    // V = 0.125 is Y = 0 with fy = 0.5.
    Patch patch = surface();
    applyBrush(brush, image.view(), {0.96875f, 0.875f, 0}, patch);
    glm::dvec3 expected = 0.125 * 0.5 * image.colour(3, 0) + 0.875 * 0.5 * image.colour(0, 0) +
                          0.125 * 0.5 * image.colour(3, 1) + 0.875 * 0.5 * image.colour(0, 1);
    expectNear(patch.diffuse, expected, "diffuse");
}

TEST(BrushTypes, WhatEachChanges) {
    Image image{1, 1, 3, {51, 102, 204}};
    glm::dvec3 c(0.2, 0.4, 0.8);
    glm::vec3 centre(0, 0, 0);
    Patch before = surface();
    auto applyType = [&](BrushType type) {
        Brush brush = makeBrush(BrushWrap::Flat, {0, 0, 0}, {1, 1, 1});
        brush.type = type;
        Patch patch = surface();
        applyBrush(brush, image.view(), centre, patch);
        return patch;
    };

    Patch color = applyType(BrushType::Color);
    expectNear(color.diffuse, c, "COLOR diffuse");
    EXPECT_EQ(color.reflect, before.reflect);
    EXPECT_EQ(color.specular, before.specular);

    Patch reflect = applyType(BrushType::Reflect);
    expectNear(reflect.reflect, c, "REFLECT reflect");
    expectNear(reflect.diffuse, glm::dvec3(before.diffuse) * (1.0 - c), "REFLECT diffuse");
    EXPECT_EQ(reflect.transpar, before.transpar);

    Patch filter = applyType(BrushType::Filter);
    expectNear(filter.transpar, c, "FILTER transpar");
    expectNear(filter.difftrans, c, "FILTER difftrans");
    expectNear(filter.diffuse, glm::dvec3(before.diffuse) * (1.0 - c), "FILTER diffuse");
    EXPECT_EQ(filter.reflect, before.reflect);

    Patch specular = applyType(BrushType::Specular);
    expectNear(specular.specular, c, "SPECULAR specular");
    EXPECT_EQ(specular.diffuse, before.diffuse);

    // Altitude on a one-pixel image: every neighbour is itself, so no tilt.
    Patch altitude = applyType(BrushType::Altitude);
    EXPECT_EQ(altitude.normal, before.normal);
    EXPECT_EQ(altitude.diffuse, before.diffuse);
}

TEST(BrushTypes, GreyImagesAndEmptyViews) {
    Image grey{2, 1, 1, {0, 255}};
    Brush brush = makeBrush(BrushWrap::Flat, {0, 0, 0}, {1, 1, 1});
    Patch patch = surface();
    applyBrush(brush, grey.view(), {0.5f, 0, 0}, patch);
    expectNear(patch.diffuse, glm::dvec3(1.0), "grey");
    Image greyAlpha{2, 1, 2, {10, 0, 128, 0}};
    applyBrush(brush, greyAlpha.view(), {0.5f, 0, 0}, patch);
    expectNear(patch.diffuse, glm::dvec3(128.0 / 255), "grey + alpha");
    Image rgba{1, 1, 4, {255, 0, 51, 7}};
    applyBrush(brush, rgba.view(), {0, 0, 0}, patch);
    expectNear(patch.diffuse, glm::dvec3(1, 0, 0.2), "rgba");

    Patch untouched = surface();
    applyBrush(brush, BrushImageView{}, {0, 0, 0}, untouched);
    EXPECT_EQ(untouched.diffuse, surface().diffuse);
}

// A horizontal (or vertical) ramp: red = step·column (or row).
Image ramp(unsigned width, unsigned height, int step, bool alongRows) {
    Image image{width, height, 3, {}};
    for (unsigned y = 0; y < height; ++y)
        for (unsigned x = 0; x < width; ++x) {
            image.pixels.push_back(static_cast<std::uint8_t>(step * (alongRows ? y : x)));
            image.pixels.push_back(99);
            image.pixels.push_back(7);
        }
    return image;
}

TEST(AltitudeBrush, RampTiltsTheNormalAnalytically) {
    Brush brush = makeBrush(BrushWrap::Flat, {0, 0, 0}, {1, 1, 1});
    brush.type = BrushType::Altitude;
    const double du = 10.0 / 255;
    Image columns = ramp(8, 8, 10, false);
    // Interior points, including fractional positions (the bilinear ramp is still linear).
    for (glm::vec3 hit :
         {glm::vec3(0, 0, 0), glm::vec3(-0.3f, 0.2f, 0), glm::vec3(0.41f, -0.6f, 0)}) {
        Patch patch = surface();
        applyBrush(brush, columns.view(), hit, patch);
        // N + du·(ẑ × ŷ) = (−du, 0, 1): tilted away from the rising side by atan(du).
        expectNear(patch.normal, glm::normalize(glm::dvec3(-du, 0, 1)), "normal");
        EXPECT_NEAR(std::acos(patch.normal.z), std::atan(du), 1e-6);
    }
    // Rows: −dv·(ẑ × x̂) = (0, −dv, 0).
    Image rows = ramp(8, 8, 10, true);
    Patch patch = surface();
    applyBrush(brush, rows.view(), {0.1f, 0.1f, 0}, patch);
    expectNear(patch.normal, glm::normalize(glm::dvec3(0, -du, 1)), "normal");
    // At the right border the neighbour wraps to column 0: a drop of 70 steps.
    Patch border = surface();
    applyBrush(brush, columns.view(), {0.9f, 0, 0}, border); // X = 7, fx = 0.6
    double a = 0.4 * 70.0 / 255 + 0.6 * 0.0;
    double right = 0.4 * 0.0 + 0.6 * 10.0 / 255;
    expectNear(border.normal, glm::normalize(glm::dvec3(-(right - a), 0, 1)), "border normal");
}

TEST(AltitudeBrush, UsesTheBrushAxesAndAnyNormal) {
    Brush brush;
    brush.type = BrushType::Altitude;
    brush.wrap = BrushWrap::Flat;
    brush.axes = axesFromAlign({0, 0, 0}, {20, -35, 50}, {1, 1, 1});
    Image columns = ramp(8, 8, 10, false);
    Patch patch = surface();
    patch.normal = glm::normalize(glm::vec3(0.3f, -0.2f, 1));
    glm::dvec3 n(patch.normal);
    applyBrush(brush, columns.view(), brush.axes.pos + 0.1f * brush.axes.z, patch);
    glm::dvec3 expected =
        glm::normalize(n + (10.0 / 255) * glm::cross(n, glm::dvec3(brush.axes.y)));
    expectNear(patch.normal, expected, "normal");
}

} // namespace
} // namespace rs::texture
