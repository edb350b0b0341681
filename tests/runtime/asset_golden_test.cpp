// Golden files: the committed square asset in both forms, written by an independent script
// (tests/data/assets/make_square_golden.py) from the documented layout, and the docs' examples.
#include <gtest/gtest.h>

#include "asset_test_support.hpp"

#include "meko/internal/file_io.hpp"

namespace meko::format_test {
namespace {

TEST(AssetGolden, BinaryEncodingIsByteExact)
{
    EXPECT_EQ(encode_asset_binary(square_asset()), read_file_bytes(data_path("assets/square.meko")));
}

TEST(AssetGolden, TexturedBinaryEncodingIsByteExact)
{
    EXPECT_EQ(encode_asset_binary(textured_square_asset()),
              read_file_bytes(data_path("assets/square-textured.meko")));
    expect_same_asset(read_asset(data_path("assets/square-textured.meko")), textured_square_asset());
}

TEST(AssetGolden, JsonEncodingIsByteExact)
{
    EXPECT_EQ(encode_asset_json(square_asset()), read_text(data_path("assets/square.meko.json")));
}

TEST(AssetGolden, BothFormsDecodeToTheSameAsset)
{
    expect_same_asset(read_asset(data_path("assets/square.meko")), square_asset());
    expect_same_asset(read_asset(data_path("assets/square.meko.json")), square_asset());
}

TEST(AssetGolden, TheSourceHashIsFnv1aOfTheHullSource)
{
    // The value the independent Python script computed for the same text.
    EXPECT_EQ(square_asset().source_hash, 0x4820a2d6acc85aa2ull);
}

TEST(AssetGolden, TheDocumentationShowsTheCommittedExamples)
{
    const std::string doc = read_text(data_path("../../docs/formats.md"));
    for (const char* example : {"assets/square.meko.json", "scenes/example.scene.json"})
        EXPECT_NE(doc.find(read_text(data_path(example))), std::string::npos)
            << example << " is not shown verbatim in docs/formats.md";
}

} // namespace
} // namespace meko::format_test
