// The mesh fuzz target's findings (docs/reliability.md, "Findings"), one test each: the input bytes
// of the reproducer (in tests/fuzz/corpus/mesh/, replayed by fuzz_replay.mesh) decoded as the
// target decodes them. Every algorithm must give a valid mesh or a meko::Error, nothing else.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "../fuzz/fuzz_mesh_input.hpp"
#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen {
namespace {

double signed_triangle_area(const Asset& asset, const AssetTriangle& t)
{
    const Vec2 a = asset.positions[t.a];
    return 0.5 * cross(asset.positions[t.b] - a, asset.positions[t.c] - a);
}

// The contract of a returned mesh: finite, every fill triangle counter-clockwise with positive area,
// every particle on some fill triangle, the triangles tiling the hull polygon.
void expect_valid_mesh(const Asset& asset)
{
    for (Vec2 p : asset.positions) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
    std::vector<bool> on_triangle(asset.positions.size(), false);
    double tiled = 0.0;
    for (const AssetTriangle& t : asset.triangles) {
        const double area = signed_triangle_area(asset, t);
        EXPECT_GT(area, 0.0) << "fill triangle " << t.a << " " << t.b << " " << t.c;
        tiled += area;
        on_triangle[t.a] = on_triangle[t.b] = on_triangle[t.c] = true;
    }
    for (std::size_t i = 0; i < on_triangle.size(); ++i)
        EXPECT_TRUE(on_triangle[i]) << "particle " << i << " lies on no fill triangle";
    std::vector<Vec2> hull;
    for (std::uint32_t h : asset.hull) hull.push_back(asset.positions[h]);
    double twice = 0.0;
    for (std::size_t k = 0; k < hull.size(); ++k) twice += cross(hull[k], hull[(k + 1) % hull.size()]);
    EXPECT_NEAR(tiled, 0.5 * twice, 1e-9 * std::abs(0.5 * twice));
}

struct Outcome {
    int meshes = 0;
    std::vector<std::string> errors; // meko::Error messages
};

// Runs every algorithm; anything but a valid mesh or a meko::Error fails the test.
Outcome mesh_with_every_algorithm(const std::vector<std::uint8_t>& input)
{
    const HullSource source = fuzz::mesh_input(input);
    Outcome outcome;
    for (Algorithm algorithm : all_algorithms()) {
        SCOPED_TRACE(to_string(algorithm));
        try {
            const Asset asset = build_mesh(source, algorithm);
            expect_valid_mesh(asset);
            ++outcome.meshes;
        } catch (const Error& e) {
            outcome.errors.emplace_back(e.what());
        } catch (const std::exception& e) {
            ADD_FAILURE() << "not a meko::Error: " << e.what();
        } catch (...) {
            ADD_FAILURE() << "not a meko::Error: an exception of unknown type";
        }
    }
    return outcome;
}

std::string refusal(const std::vector<std::uint8_t>& input)
{
    try {
        (void)normalised_hull(fuzz::mesh_input(input).hull, "fuzz");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// A star whose vertex 8 was moved to the middle of edge 1-2 (rounded: 1e-14 off it). Refinement
// ran without end (libFuzzer) or failed a CGAL assertion (GCC build with CGAL's checks).
TEST(MeshFuzzFindings, RefinedNearTouchingVertexIsRefused)
{
    const std::vector<std::uint8_t> input{0x02, 0x08, 0x08, 0x12, 0x01, 0x40, 0xc8, 0x00,
                                          0x00, 0x02, 0x00, 0x12, 0x01, 0x40, 0xc8, 0x00,
                                          0x00, 0x02, 0x00, 0x00, 0x00, 0x05, 0x00, 0x0a};
    EXPECT_NE(refusal(input).find("hull[8]: nearly touches edge 1 "), std::string::npos) << refusal(input);
    const Outcome outcome = mesh_with_every_algorithm(input);
    EXPECT_EQ(outcome.meshes, 0);
}

// The same kind of polygon: UBSan reported a member call on a null face inside CGAL's triangulation
// (libFuzzer), a CGAL assertion failed in refinement (GCC build).
TEST(MeshFuzzFindings, CgalNullFaceTouchingPolygonIsRefused)
{
    const std::vector<std::uint8_t> input{0x02, 0x00, 0x08, 0x12, 0x00, 0x00, 0x0a, 0x00, 0x14,
                                          0xc8, 0x0a, 0x1e, 0x0a, 0xc8, 0x1e, 0x0a, 0x0a, 0xc8,
                                          0x0a, 0x1a, 0x0a, 0xc8, 0x0a, 0x1a, 0x0a};
    EXPECT_NE(refusal(input).find("hull[8]: nearly touches edge 1 "), std::string::npos) << refusal(input);
    const Outcome outcome = mesh_with_every_algorithm(input);
    EXPECT_EQ(outcome.meshes, 0);
}

// The rule behind the two findings above, on a hand-made notch whose tip comes down to the bottom
// edge: touching it exactly, within rounding of it, or clearly above it.
TEST(MeshFuzzFindings, VertexNearANonAdjacentEdgeIsRefused)
{
    auto notch = [](double tip_y) {
        return std::vector<Vec2>{{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, tip_y}, {4, 10}, {0, 10}};
    };
    EXPECT_THROW((void)normalised_hull(notch(0.0), "notch"), Error); // the tip touches edge 0
    try {
        (void)normalised_hull(notch(1e-11), "notch");
        ADD_FAILURE() << "a vertex 1e-11 from edge 0 was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.field(), "hull[4]");
        EXPECT_EQ(e.problem().rfind("nearly touches edge 0 (hull[0] to hull[1]): 1e-11 from it", 0), 0u)
            << e.what();
    }
    EXPECT_EQ(normalised_hull(notch(1e-6), "notch").size(), 7u);
}

// A simple star, resampled, calibrated coefficients: greedy's ear clipping of a face it left open
// ended on three nearly collinear particles of a straight run, a flat triangle, so a particle got no
// mass and calibrated_masses threw std::logic_error. Every algorithm meshes it now.
TEST(MeshFuzzFindings, Abort92983de0GivesValidMeshes)
{
    const std::vector<std::uint8_t> input{0x01, 0xc2, 0x18, 0x5b, 0x40, 0x18, 0x5b, 0x96, 0x1e,
                                          0x3c, 0x14, 0x5a, 0xf8, 0x9b, 0xf5, 0x9b, 0xf5, 0x9b,
                                          0xf5, 0x87, 0x64, 0x0a, 0x64, 0x0a, 0x64, 0x0a, 0x31};
    const Outcome outcome = mesh_with_every_algorithm(input);
    EXPECT_EQ(outcome.meshes, static_cast<int>(all_algorithms().size()));
    for (const std::string& e : outcome.errors) ADD_FAILURE() << e;
}

// A simple star, resampled: greedy returned clockwise fill triangles (slivers of a straight run that
// rounding flipped). Every algorithm meshes it now.
TEST(MeshFuzzFindings, FlatFillTriangleE60784c8IsGone)
{
    const std::vector<std::uint8_t> input{0x01, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
                                          0x13, 0x14, 0x0a, 0xc8, 0x0a, 0x14, 0x14, 0x0a,
                                          0xc8, 0x0a, 0x0a, 0xc8, 0x0a, 0x14, 0x0a};
    const Outcome outcome = mesh_with_every_algorithm(input);
    EXPECT_EQ(outcome.meshes, static_cast<int>(all_algorithms().size()));
    for (const std::string& e : outcome.errors) ADD_FAILURE() << e;
}

// A square, resampled into collinear runs: greedy returned a flat fill triangle. Every algorithm
// meshes it now.
TEST(MeshFuzzFindings, FlatFillTriangleFd1bc213IsGone)
{
    const std::vector<std::uint8_t> input{0x01, 0x64, 0x0a, 0x64, 0x0a, 0x64, 0x0a, 0x64, 0x0a, 0x64, 0x0a};
    const Outcome outcome = mesh_with_every_algorithm(input);
    EXPECT_EQ(outcome.meshes, static_cast<int>(all_algorithms().size()));
    for (const std::string& e : outcome.errors) ADD_FAILURE() << e;
}

} // namespace
} // namespace meko::meshgen
