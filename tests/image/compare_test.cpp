#include "image/compare.h"

#include <cmath>
#include <gtest/gtest.h>

namespace rs {
namespace {

TEST(CompareImages, IdenticalImages) {
    Image a = Image::blank(4, 3);
    a.pixels[5] = 77;
    auto d = compareImages(a, a);
    ASSERT_TRUE(d.ok());
    EXPECT_TRUE(d->identical());
    EXPECT_EQ(d->pixelCount, 12u);
    EXPECT_EQ(d->rmse, 0.0);
    EXPECT_TRUE(std::isinf(d->psnr));
    EXPECT_EQ(describe(*d), "identical (12 pixels)");
}

TEST(CompareImages, MeasuresAndWhere) {
    Image a = Image::blank(4, 3);
    Image b = a;
    b.pixel(2, 1)[1] = 30;
    b.pixel(3, 2)[2] = 10;
    auto d = compareImages(a, b);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d->differingPixels, 2u);
    EXPECT_EQ(d->maxError, 30);
    EXPECT_EQ(d->maxErrorX, 2u);
    EXPECT_EQ(d->maxErrorY, 1u);
    EXPECT_EQ(d->maxErrorChannel, 1u);
    double rmse = std::sqrt((30.0 * 30 + 10.0 * 10) / 36.0);
    EXPECT_DOUBLE_EQ(d->rmse, rmse);
    EXPECT_DOUBLE_EQ(d->rmseUnit, rmse / 255.0);
    EXPECT_DOUBLE_EQ(d->psnr, 20 * std::log10(255.0 / rmse));
    EXPECT_NE(describe(*d).find("2 of 12 pixels differ"), std::string::npos) << describe(*d);
    EXPECT_NE(describe(*d).find("green at (2, 1)"), std::string::npos) << describe(*d);
}

TEST(CompareImages, RgbAgainstRgbaCountsAsOpaque) {
    Image rgb = Image::blank(2, 1);
    Image rgba = Image::blank(2, 1, 4);
    rgba.pixel(0, 0)[3] = 255;
    rgba.pixel(1, 0)[3] = 255;
    EXPECT_TRUE(compareImages(rgb, rgba)->identical());
    rgba.pixel(1, 0)[3] = 0;
    auto d = compareImages(rgba, rgb);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d->maxError, 255);
    EXPECT_EQ(d->maxErrorChannel, 3u);
}

TEST(CompareImages, DifferentSizesAreAnError) {
    auto d = compareImages(Image::blank(2, 2), Image::blank(2, 3));
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.error().message.find("2x2 and 2x3"), std::string::npos);
    EXPECT_FALSE(compareImages(Image{2, 2, 3, {}}, Image::blank(2, 2)).ok());
}

} // namespace
} // namespace rs
