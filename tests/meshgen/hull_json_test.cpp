#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/internal/checksum.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

namespace meko::meshgen {
namespace {

std::string hull_text(const std::string& hull, const std::string& extra = "")
{
    return R"({"format": "meko-hull", "version": 1, "name": "t", "hull": )" + hull + extra + "}";
}

// The message of the meko::Error that decoding `text` throws ("" when it does not throw).
std::string decode_error(const std::string& text)
{
    try {
        decode_hull_json(text, "t.hull.json");
    } catch (const Error& e) {
        EXPECT_EQ(e.source(), "t.hull.json");
        return e.what();
    }
    return "";
}

const std::string square = "[[0,0],[1,0],[1,1],[0,1]]";

TEST(HullJson, DecodesHullMaterialAndOptions)
{
    const HullSource s = decode_hull_json(
        hull_text(
            square,
            R"(, "material": {"mode": "calibrated", "stiffness": 500, "density": 2, "hull": {"stiffness": 7,
        "damping": 1}, "stretch_limit": true}, "meshing": {"min_angle_deg": 5, "lloyd_iterations": 3})"),
        "t.hull.json");
    EXPECT_EQ(s.name, "t");
    ASSERT_EQ(s.hull.size(), 4u);
    EXPECT_EQ(s.hull[2].x, 1.0);
    EXPECT_EQ(s.material.mode, CoefficientMode::calibrated);
    EXPECT_EQ(s.material.stiffness, 500.0);
    EXPECT_EQ(s.material.density, 2.0);
    EXPECT_EQ(s.material.hull.stiffness, 7.0);
    EXPECT_TRUE(s.material.stretch_limit);
    EXPECT_EQ(s.options.min_angle_deg, 5.0);
    EXPECT_EQ(s.options.lloyd_iterations, 3);
    EXPECT_EQ(s.options.refine_min_angle_deg, MeshOptions{}.refine_min_angle_deg);
}

TEST(HullJson, SourceHashIsFnv1aOfTheBytes)
{
    const std::string text = hull_text(square);
    const auto* bytes = reinterpret_cast<const std::byte*>(text.data());
    EXPECT_EQ(decode_hull_json(text, "t").source_hash, fnv1a64({bytes, text.size()}));
    EXPECT_NE(decode_hull_json(text + " ", "t").source_hash, decode_hull_json(text, "t").source_hash);
}

TEST(HullJson, EncodeRoundTrips)
{
    HullSource s = test::hull_of("round", {{0, 0}, {2, 0}, {1, 1.5}});
    s.material.mode = CoefficientMode::calibrated;
    s.material.external_factor = 0.125;
    s.material.pressure = 250.0;
    s.material.shape_stiffness = 0.5;
    s.material.shape_linear = 0.125;
    s.options.refine_max_edge = 0.3;
    s.options.resample_spacing = 0.1;
    const HullSource back = decode_hull_json(encode_hull_json(s), "encoded");
    EXPECT_EQ(back.name, s.name);
    EXPECT_EQ(back.hull, s.hull);
    EXPECT_EQ(back.material.mode, s.material.mode);
    EXPECT_EQ(back.material.external_factor, 0.125);
    EXPECT_EQ(back.material.pressure, 250.0);
    EXPECT_EQ(back.material.shape_stiffness, 0.5);
    EXPECT_EQ(back.material.shape_linear, 0.125);
    EXPECT_EQ(back.options.refine_max_edge, 0.3);
    EXPECT_EQ(back.options.resample_spacing, 0.1);
    EXPECT_EQ(encode_hull_json(back), encode_hull_json(s));
}

TEST(HullJson, WithoutAMaterialAHullIsRubberAndPresetsRoundTrip)
{
    const HullSource plain = decode_hull_json(hull_text(square), "t.hull.json");
    EXPECT_EQ(plain.material.mode, CoefficientMode::preset);
    EXPECT_EQ(plain.material.preset, MaterialPreset::rubber);
    EXPECT_EQ(plain.material.sag, 0.0);
    const HullSource jelly = decode_hull_json(
        hull_text(square, R"(, "material": {"preset": "jelly", "sag": 0.05})"), "t.hull.json");
    EXPECT_EQ(jelly.material.preset, MaterialPreset::jelly);
    EXPECT_EQ(jelly.material.sag, 0.05);
    EXPECT_EQ(decode_hull_json(encode_hull_json(jelly), "back").material, jelly.material);
    EXPECT_NE(decode_error(hull_text(square, R"(, "material": {"preset": "jely"})"))
                  .find("material.preset: must be \"jelly\", \"rubber\" or \"firm\", got \"jely\""),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "material": {"sag": 0.5})"))
                  .find("material.sag: must be in [0, 0.3]"),
              std::string::npos);
}

TEST(HullJson, RejectsUnknownFormatAndVersion)
{
    EXPECT_NE(decode_error(R"({"format": "other", "version": 1, "name": "t", "hull": [[0,0],[1,0],[0,1]]})")
                  .find("format: expected \"meko-hull\""),
              std::string::npos);
    EXPECT_NE(
        decode_error(R"({"format": "meko-hull", "version": 2, "name": "t", "hull": [[0,0],[1,0],[0,1]]})")
            .find("version: unsupported version 2"),
        std::string::npos);
    EXPECT_NE(decode_error(R"({"version": 1, "name": "t", "hull": []})").find("format: missing"),
              std::string::npos);
}

TEST(HullJson, RejectsUnknownKeys)
{
    EXPECT_NE(decode_error(hull_text(square, R"(, "colour": 3)")).find("colour: unknown key"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "material": {"stifness": 3})"))
                  .find("material.stifness: unknown key"),
              std::string::npos);
    EXPECT_NE(
        decode_error(hull_text(square, R"(, "meshing": {"angle": 3})")).find("meshing.angle: unknown key"),
        std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "material": {"hull": {"k": 1}})"))
                  .find("material.hull.k: unknown key"),
              std::string::npos);
}

TEST(HullJson, RejectsBadFieldValues)
{
    EXPECT_NE(decode_error("{not json").find("invalid JSON"), std::string::npos);
    // A number beyond double's range is refused with a message, not an escaped exception (fuzzing).
    EXPECT_NE(decode_error(hull_text("[[0,0],[1e333,0],[0,1]]")).find("invalid JSON"), std::string::npos);
    EXPECT_NE(decode_error(hull_text("[[0,0],[1],[0,1]]")).find("hull[1]: must be a pair"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "material": {"mode": "soft"})")).find("material.mode"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "material": {"density": -1})"))
                  .find("material.density: must be in"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "material": {"shape_stiffness": 1.5})"))
                  .find("material.shape_stiffness: must be in"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "material": {"pressure": -3})"))
                  .find("material.pressure: must be in"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "meshing": {"lloyd_iterations": 1.5})"))
                  .find("meshing.lloyd_iterations: expected an integer, got 1.5"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text(square, R"(, "meshing": {"refine_min_angle_deg": 40})"))
                  .find("meshing.refine_min_angle_deg"),
              std::string::npos);
    EXPECT_NE(
        decode_error(R"({"format": "meko-hull", "version": 1, "name": "a/b", "hull": [[0,0],[1,0],[0,1]]})")
            .find("name: must not contain path separators"),
        std::string::npos);
}

// The hull reader is the runtime's guarded JSON reader: the same refusals, each one line, as an
// asset or scene file gets, before a document is built.
TEST(HullJson, RefusesOverDeepRepeatedKeyAndOversizedFilesWithOneMessage)
{
    const std::string deep =
        hull_text(square, R"(, "material": )" + std::string(40, '[') + std::string(40, ']'));
    EXPECT_EQ(decode_error(deep), "t.hull.json: JSON nested deeper than 32 levels at byte 129");
    EXPECT_EQ(decode_error(hull_text(square, R"(, "name": "u")")),
              "t.hull.json: name: key appears twice in the same object");
    EXPECT_EQ(decode_error(hull_text(square, R"(, "material": {"density": 2, "density": 3})")),
              "t.hull.json: density: key appears twice in the same object");
    std::string huge = hull_text(square, ", \"pad\": \"");
    huge.resize((std::size_t{256} << 20) + 1, ' ');
    EXPECT_EQ(decode_error(huge),
              "t.hull.json: 268435457 bytes of JSON, more than the 256 MiB a .hull.json may have");
}

TEST(HullJson, RejectsInvalidPolygons)
{
    EXPECT_NE(decode_error(hull_text("[[0,0],[1,0]]")).find("hull: needs at least 3 vertices, got 2"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text("[[0,0],[1,0],[1,1],[0,1],[0,0]]")).find("hull[4]: repeats hull[0]"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text("[[1e9,0],[1e9,1e-4],[1e9,1e-4],[1e9,2e-4]]"))
                  .find("hull: extent 0.0002 is too small for coordinates of magnitude 1e+09"),
              std::string::npos);
    EXPECT_NE(decode_error(hull_text("[[0,0],[2,0],[0,1],[1,1.5]]")).find("hull: edges 1 and 3 cross"),
              std::string::npos);
}

std::string polygon_error(std::vector<Vec2> polygon)
{
    try {
        normalised_hull(polygon, "p");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(NormalisedHull, RejectsFewerThanThreeVertices)
{
    EXPECT_EQ(polygon_error({{0, 0}, {1, 1}}), "p: hull: needs at least 3 vertices, got 2");
}

TEST(NormalisedHull, RejectsNonFiniteAndImpreciseCoordinates)
{
    EXPECT_EQ(polygon_error({{0, 0}, {NAN, 0}, {0, 1}}), "p: hull[1]: coordinate is not a finite number");
    EXPECT_EQ(polygon_error({{0, 0}, {1, 0}, {0, INFINITY}}),
              "p: hull[2]: coordinate is not a finite number");
    // No absolute limit: large coordinates are fine while the extent keeps its precision.
    EXPECT_EQ(polygon_error({{0, 0}, {2e6, 0}, {0, 1}}), "");
    EXPECT_EQ(polygon_error({{3e12, 3e12}, {3e12 + 1e7, 3e12}, {3e12, 3e12 + 1e7}}), "");
    EXPECT_EQ(polygon_error({{3e12, 3e12}, {3e12 + 1e6, 3e12}, {3e12, 3e12 + 1e6}}),
              "p: hull: extent 1.41e+06 is too small for coordinates of magnitude 3e+12 (less than 1e-06 of "
              "it): too few significant digits describe the shape; move it nearer the origin");
}

TEST(NormalisedHull, RejectsRepeatedAndNearDuplicateVertices)
{
    EXPECT_EQ(polygon_error({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), "p: hull[2]: repeats hull[1]");
    EXPECT_EQ(polygon_error({{0, 0}, {1, 0}, {1, 1e-12}, {0, 1}}), "p: hull[2]: nearly duplicates hull[1]");
    // The tolerance is relative to the hull's size: the same gap in a tiny hull is fine.
    EXPECT_EQ(polygon_error({{0, 0}, {1e-9, 0}, {1e-9, 1e-12}, {0, 1e-9}}), "");
}

TEST(NormalisedHull, NamesCrossingAndTouchingEdges)
{
    // Bow tie: edge 0 (v0-v1) crosses edge 2 (v2-v3).
    EXPECT_EQ(polygon_error({{0, 0}, {2, 2}, {2, 0}, {0, 3}}), "p: hull: edges 0 and 2 cross");
    // Vertex 3 lies on edge 0, where edges 2 and 3 meet it.
    EXPECT_EQ(polygon_error({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}), "p: hull: edges 0 and 2 touch");
    // Edge 1 folds back over edge 0.
    EXPECT_EQ(polygon_error({{0, 0}, {2, 0}, {1, 0}, {1, 1}}), "p: hull: edges 0 and 1 overlap");
}

TEST(NormalisedHull, RejectsZeroArea)
{
    EXPECT_EQ(polygon_error({{0, 0}, {1, 1}, {2, 2}}), "p: hull: has zero area");
}

TEST(NormalisedHull, TurnsClockwiseCounterClockwiseKeepingVertexZero)
{
    const std::vector<Vec2> clockwise = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    const std::vector<Vec2> ccw = normalised_hull(clockwise, "p");
    const std::vector<Vec2> expected = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    EXPECT_EQ(ccw, expected);
    EXPECT_EQ(normalised_hull(expected, "p"), expected);
}

TEST(ResampledHull, SubdividesLongEdgesKeepingCorners)
{
    const std::vector<Vec2> unit_square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const std::vector<Vec2> out = resampled_hull(unit_square, 0.3, "p");
    ASSERT_EQ(out.size(), 16u); // ceil(1 / 0.3) = 4 parts per edge
    EXPECT_EQ(out[0], unit_square[0]);
    EXPECT_EQ(out[4], unit_square[1]);
    EXPECT_EQ(out[8], unit_square[2]);
    for (std::size_t k = 0; k < out.size(); ++k)
        EXPECT_LE(length(out[(k + 1) % out.size()] - out[k]), 0.3 + 1e-12);
    EXPECT_NO_THROW(normalised_hull(out, "p"));
    EXPECT_THROW(resampled_hull(unit_square, 1e-9, "p"), Error);
    EXPECT_THROW(resampled_hull(unit_square, 0.0, "p"), Error);
}

// Resampling a needle-sharp corner puts new particles a hair from edges they are no longer next
// to (and from each other): the resampled hull is validated again and refused, naming the spacing.
TEST(ResampledHull, IsValidatedAgain)
{
    const std::vector<Vec2> needle = {{0, 0}, {10, 0}, {0, 5e-8}};
    ASSERT_NO_THROW(normalised_hull(needle, "p"));
    HullSource source;
    source.name = "needle";
    source.hull = needle;
    source.options.resample_spacing = 1.0;
    for (Algorithm a : {Algorithm::cdt, Algorithm::greedy}) {
        try {
            build_mesh(source, a);
            ADD_FAILURE() << to_string(a) << ": no error";
        } catch (const Error& e) {
            EXPECT_EQ(e.field(), "meshing.resample_spacing") << e.what();
            EXPECT_NE(std::string(e.what()).find("resampled at this spacing is not valid: hull["),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(HullJson, SamplesAllDecode)
{
    const auto hulls = test::sample_hulls();
    EXPECT_GE(hulls.size(), 10u);
}

} // namespace
} // namespace meko::meshgen
