// DISTRIB SOFTSHADOW m ADAPTIVE: the corners of each block of light cells first, the rest only
// where they differ. Where nothing is in a light's way it gives the fixed grid's pixels; in a
// penumbra it stays close to the grid with a fraction of the rays; it is deterministic.
#include "image/compare.h"
#include "render/renderer.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <string>

namespace rs {
namespace {

// A floor, a ball and a card under a large light: umbra, wide penumbrae, and lit floor.
std::string penumbraScene(const std::string& distrib) {
    return "SETSCREEN 96 72\nSETCAMERA <0,5,-9> <0,0.5,0> <0,1,0> 50 38\n"
           "SETWORLD [20,20,40] [20,20,20] RANDJIT\n"
           "POINTLIGHT <-3,7,-2> [255,255,240] SIZE 2 SHADOW\n" +
           distrib +
           "\nNEWSURFACE floor\nDIFFUSE [220,220,220]\nSPECULAR [0,0,0]\n"
           "NEWSURFACE ball\nDIFFUSE [200,60,40]\n"
           "PLANE floor\nSPHERE ball <0,1,0> 1\n"
           "TRIANGLE ball <1.5,0,1> <2.5,0,1.2> <2,2,1.1>\nSTARTRENDER\n";
}

struct Render {
    Image image;
    render::RenderStats stats;
};

Render renderWith(const std::string& script, render::RenderOptions options = {}) {
    std::string errors;
    auto file = test::compile(script, &errors);
    EXPECT_TRUE(file) << errors;
    Render r;
    if (file) r.image = render::renderJob(file->root(), 0, options, &r.stats);
    return r;
}

TEST(AdaptiveSoftShadow, StaysCloseToTheGridWithFewerRays) {
    Render grid = renderWith(penumbraScene("DISTRIB SOFTSHADOW 8"));
    Render adaptive = renderWith(penumbraScene("DISTRIB SOFTSHADOW 8 ADAPTIVE"));
    render::RenderOptions otherSeed;
    otherSeed.seed = 1;
    Render reseeded = renderWith(penumbraScene("DISTRIB SOFTSHADOW 8"), otherSeed);
    auto diff = compareImages(adaptive.image, grid.image);
    auto noise = compareImages(reseeded.image, grid.image);
    ASSERT_TRUE(diff && noise);
    // The picture differs only where a block's corners agreed but a cell inside did not: less
    // than the grid's own jitter moves it from one seed to another.
    EXPECT_LT(diff->rmse, 0.8 * noise->rmse) << describe(*diff) << " against " << describe(*noise);
    EXPECT_GT(diff->rmse, 0.0) << "some cells were inferred wrongly, else the mode did nothing";
    EXPECT_LT(adaptive.stats.rays.shadow * 3, grid.stats.rays.shadow);
    EXPECT_GT(adaptive.stats.rays.shadowInferred, grid.stats.rays.shadow / 2);
    EXPECT_EQ(grid.stats.rays.shadowInferred, 0u);
}

TEST(AdaptiveSoftShadow, GivesTheGridsPixelsWhereEveryBlockIsTracedWhole) {
    // With 2×2 cells every block is traced whole, so nothing is inferred.
    Render grid = renderWith(penumbraScene("DISTRIB SOFTSHADOW 2"));
    Render adaptive = renderWith(penumbraScene("DISTRIB SOFTSHADOW 2 ADAPTIVE"));
    EXPECT_EQ(adaptive.image.pixels, grid.image.pixels);
    EXPECT_EQ(adaptive.stats.rays.shadowInferred, 0u);
}

TEST(AdaptiveSoftShadow, RsrunsOverrideAndThreadCountsChangeNothing) {
    std::string adaptiveScript = penumbraScene("DISTRIB SOFTSHADOW 6 ADAPTIVE");
    render::RenderOptions asGrid;
    asGrid.adaptiveSoftShadow = false;
    EXPECT_EQ(renderWith(adaptiveScript, asGrid).image.pixels,
              renderWith(penumbraScene("DISTRIB SOFTSHADOW 6")).image.pixels);
    render::RenderOptions asAdaptive, one, three;
    asAdaptive.adaptiveSoftShadow = true;
    one.threads = 1;
    three.threads = 3;
    Image a = renderWith(adaptiveScript, one).image;
    EXPECT_EQ(a.pixels, renderWith(adaptiveScript, three).image.pixels);
    EXPECT_EQ(a.pixels, renderWith(penumbraScene("DISTRIB SOFTSHADOW 6"), asAdaptive).image.pixels);
}

} // namespace
} // namespace rs
