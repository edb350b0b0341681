// Hulls far from the origin: meshed re-centred, so a 1 m body at a million metres bakes like the
// same body at the origin; only a hull too small for the precision of its coordinates is refused.

#include <gtest/gtest.h>

#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

// The blob sample (no symmetry, so no exact ties that rounding could break either way) scaled
// to a 1 m box, with its lower left corner at `corner`.
HullSource metre_blob(Vec2 corner)
{
    HullSource blob = read_hull_file(std::string(MEKO_SAMPLES_DIR) + "/hulls/blob.hull.json");
    Vec2 lo = blob.hull[0];
    Vec2 hi = blob.hull[0];
    for (Vec2 p : blob.hull) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    const double scale = 1.0 / std::max(hi.x - lo.x, hi.y - lo.y);
    for (Vec2& p : blob.hull) p = corner + (p - lo) * scale;
    return blob;
}

TEST(HullPosition, AMetreHullAtAMillionMetresBakesWithEveryAlgorithm)
{
    const HullSource near = metre_blob({0.0, 0.0});
    const HullSource far = metre_blob({1.0e6, 1.0e6});
    for (Algorithm algorithm : all_algorithms()) {
        SCOPED_TRACE(to_string(algorithm));
        const Asset a = bake(near, algorithm);
        const Asset b = bake(far, algorithm);
        EXPECT_EQ(b.metrics.floppy_modes, 0);
        EXPECT_GE(b.metrics.min_triangle_angle_deg, 0.5 * a.metrics.min_triangle_angle_deg);
        // Refinement's Steiner points may land differently on coordinates rounded at 1e-10 m.
        if (algorithm == Algorithm::refined) continue;
        ASSERT_EQ(b.positions.size(), a.positions.size());
        ASSERT_EQ(b.springs.size(), a.springs.size());
        // Coordinates at 1e6 carry about 1e-10 m of rounding; the meshes agree far above it.
        EXPECT_NEAR(b.metrics.min_triangle_angle_deg, a.metrics.min_triangle_angle_deg, 1e-3);
        EXPECT_NEAR(b.metrics.stable_dt, a.metrics.stable_dt, 1e-6 * a.metrics.stable_dt);
        for (std::size_t k = 0; k < a.positions.size(); ++k)
            EXPECT_NEAR(length(b.positions[k] - a.positions[k]), 0.0, 1e-6) << k;
    }
}

TEST(HullPosition, ATinyHullFarAwayIsRefusedForPrecision)
{
    const std::vector<Vec2> tiny{{1.0e6, 1.0e6}, {1.0e6 + 1e-7, 1.0e6}, {1.0e6, 1.0e6 + 1e-7}};
    try {
        normalised_hull(tiny, "tiny.hull.json");
        FAIL() << "accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.field(), "hull");
        EXPECT_NE(std::string(e.what()).find("too small for coordinates of magnitude 1e+06"),
                  std::string::npos)
            << e.what();
    }
    // The same triangle at the origin is fine.
    const std::vector<Vec2> small{{0.0, 0.0}, {1e-7, 0.0}, {0.0, 1e-7}};
    EXPECT_NO_THROW(normalised_hull(small, "small.hull.json"));
}

} // namespace
} // namespace meko::meshgen
