// Where the sub-rays of a pixel look through the lens (render/sampling.h): every lens cell
// once, the pairs of sub-ray and lens columns (and rows) covering their grid, and with jitter
// n² strata along each axis; and the keyed permutation underneath being one.
#include "render/sampling.h"

#include <gtest/gtest.h>
#include <set>
#include <vector>

namespace rs::render {
namespace {

TEST(Lens, PermutedIndexIsAPermutationForEveryCount) {
    for (uint32_t count = 1; count <= 4100; count += count < 70 ? 1 : 37) {
        for (uint64_t key : {0ull, 1ull, 0x123456789abcdefull, ~0ull}) {
            std::vector<uint8_t> seen(count, 0);
            for (uint32_t i = 0; i < count; ++i) {
                uint32_t p = permutedIndex(i, count, key);
                ASSERT_LT(p, count);
                ASSERT_FALSE(seen[p]) << "count " << count << " key " << key;
                seen[p] = 1;
            }
        }
    }
}

TEST(Lens, PermutationsDifferBetweenKeys) {
    // Not the identity, and another key gives another order.
    size_t moved = 0, differ = 0;
    for (uint32_t i = 0; i < 64; ++i) {
        moved += permutedIndex(i, 64, 5) != i;
        differ += permutedIndex(i, 64, 5) != permutedIndex(i, 64, 6);
    }
    EXPECT_GT(moved, 48u);
    EXPECT_GT(differ, 48u);
}

TEST(Lens, SubRaysCoverTheLensAndItsStrata) {
    for (uint32_t n = 1; n <= 8; ++n)
        for (uint64_t key : {pixelKey(0, 3, 4), pixelKey(9, 100, 7)})
            for (bool jitter : {false, true}) {
                std::set<std::pair<uint32_t, uint32_t>> cells, columns, rows;
                std::set<uint32_t> fineX, fineY;
                for (uint32_t j = 0; j < n; ++j)
                    for (uint32_t i = 0; i < n; ++i) {
                        glm::dvec2 l = lensPoint(i, j, n, key, jitter);
                        ASSERT_GE(l.x, -1.0);
                        ASSERT_LT(l.x, 1.0);
                        ASSERT_GE(l.y, -1.0);
                        ASSERT_LT(l.y, 1.0);
                        double u = (l.x + 1.0) / 2.0, v = (l.y + 1.0) / 2.0;
                        auto column = static_cast<uint32_t>(u * n),
                             row = static_cast<uint32_t>(v * n);
                        cells.insert({column, row});
                        columns.insert({i, column});
                        rows.insert({j, row});
                        fineX.insert(static_cast<uint32_t>(u * n * n));
                        fineY.insert(static_cast<uint32_t>(v * n * n));
                        if (!jitter) {
                            EXPECT_DOUBLE_EQ(u * n - column, 0.5);
                            EXPECT_DOUBLE_EQ(v * n - row, 0.5);
                        }
                    }
                EXPECT_EQ(cells.size(), n * n) << "every lens cell once";
                EXPECT_EQ(columns.size(), n * n) << "sub-ray and lens columns pair evenly";
                EXPECT_EQ(rows.size(), n * n) << "sub-ray and lens rows pair evenly";
                if (jitter) {
                    EXPECT_EQ(fineX.size(), n * n) << "n² strata along x";
                    EXPECT_EQ(fineY.size(), n * n) << "n² strata along y";
                }
            }
}

} // namespace
} // namespace rs::render
