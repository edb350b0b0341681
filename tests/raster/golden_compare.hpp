#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "meko/raster/png.hpp"

namespace meko::raster::testing {

// Compares `actual` with tests/data/golden/<name>.png: a pixel differs when any channel differs by
// more than `channel_tolerance`; the test fails when more than `max_differing_fraction` of the
// pixels differ. On failure the actual image is written to <build>/golden-actual/<name>.png.
// With MEKO_UPDATE_GOLDEN=1 in the environment the golden file is (re)written instead.
inline void expect_matches_golden(const Image& actual, const std::string& name, int channel_tolerance = 4,
                                  double max_differing_fraction = 0.002)
{
    const std::filesystem::path golden =
        std::filesystem::path(MEKO_TEST_DATA_DIR) / "golden" / (name + ".png");
    const char* update = std::getenv("MEKO_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        write_png(golden, actual);
        GTEST_SKIP() << "wrote " << golden;
    }
    const std::filesystem::path failed_dir =
        std::filesystem::path(MEKO_BIN_DIR).parent_path() / "golden-actual";
    const auto keep_actual = [&] {
        std::filesystem::create_directories(failed_dir);
        write_png(failed_dir / (name + ".png"), actual);
        return (failed_dir / (name + ".png")).string();
    };
    ASSERT_TRUE(std::filesystem::exists(golden))
        << "missing golden " << golden << "; actual written to " << keep_actual();
    const Image expected = read_png(golden);
    ASSERT_EQ(expected.width(), actual.width()) << keep_actual();
    ASSERT_EQ(expected.height(), actual.height()) << keep_actual();
    long differing = 0;
    int worst = 0;
    for (int y = 0; y < actual.height(); ++y) {
        for (int x = 0; x < actual.width(); ++x) {
            const Rgba a = actual.at(x, y);
            const Rgba e = expected.at(x, y);
            const int d = std::max(
                {std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b), std::abs(a.a - e.a)});
            worst = std::max(worst, d);
            if (d > channel_tolerance) ++differing;
        }
    }
    const double fraction =
        static_cast<double>(differing) / (static_cast<double>(actual.width()) * actual.height());
    EXPECT_LE(fraction, max_differing_fraction) << differing << " pixels differ (worst channel difference "
                                                << worst << "); actual written to " << keep_actual();
}

} // namespace meko::raster::testing
