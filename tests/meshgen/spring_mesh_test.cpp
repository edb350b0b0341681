#include <gtest/gtest.h>

#include <thread>
#include <tuple>
#include <vector>

#include "meko/meshgen/meshgen.hpp"
#include "sample_hulls.hpp"

// The springs a bake writes depend only on the hull: CGAL lists a triangulation's edges in an order
// that follows where its faces were allocated, which differs between threads and runs.

namespace meko::meshgen {
namespace {

class EveryCgalMesh : public ::testing::TestWithParam<Algorithm> {};

TEST_P(EveryCgalMesh, ListsItsSpringsInCanonicalOrder)
{
    for (const HullSource& hull : test::sample_hulls()) {
        SCOPED_TRACE(hull.name);
        const Asset asset = bake(hull, GetParam());
        const std::uint32_t n = static_cast<std::uint32_t>(asset.hull.size());
        for (std::uint32_t k = 0; k < n; ++k) {
            EXPECT_EQ(asset.springs[k].kind, SpringKind::hull);
            EXPECT_EQ(asset.springs[k].i, k);
            EXPECT_EQ(asset.springs[k].j, (k + 1) % n);
        }
        for (std::size_t k = n; k < asset.springs.size(); ++k) {
            const AssetSpring& s = asset.springs[k];
            EXPECT_LT(s.i, s.j) << "spring " << k;
            if (k > n) {
                const AssetSpring& before = asset.springs[k - 1];
                EXPECT_LT(std::tuple(before.kind, before.i, before.j), std::tuple(s.kind, s.i, s.j))
                    << "spring " << k;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Cgal, EveryCgalMesh,
                         ::testing::Values(Algorithm::cdt, Algorithm::cdt_hull, Algorithm::refined),
                         [](const auto& param_info) {
                             std::string name = to_string(param_info.param);
                             std::erase(name, '-');
                             return name;
                         });

bool same_mesh(const Asset& a, const Asset& b)
{
    if (a.positions != b.positions || a.springs.size() != b.springs.size() ||
        a.triangles.size() != b.triangles.size() || a.metrics.stable_dt != b.metrics.stable_dt)
        return false;
    for (std::size_t k = 0; k < a.springs.size(); ++k) {
        const AssetSpring& s = a.springs[k];
        const AssetSpring& t = b.springs[k];
        if (s.i != t.i || s.j != t.j || s.kind != t.kind || s.rest_length != t.rest_length) return false;
    }
    for (std::size_t k = 0; k < a.triangles.size(); ++k) {
        const AssetTriangle& s = a.triangles[k];
        const AssetTriangle& t = b.triangles[k];
        if (s.a != t.a || s.b != t.b || s.c != t.c) return false;
    }
    return true;
}

// Each thread bakes every sample, starting from a different one, beside the others: a mesh may
// depend on nothing but its hull (no state shared between bakes, no order of earlier bakes). This
// does not force CGAL's faces into another address order (glibc gives each thread a heap of its
// own, filled upwards); ListsItsSpringsInCanonicalOrder is the test that catches that dependence.
TEST(Bake, GivesTheSameMeshOnAnyThreadAndHeap)
{
    const std::vector<HullSource> hulls = test::sample_hulls();
    for (const Algorithm algorithm :
         {Algorithm::greedy, Algorithm::cdt, Algorithm::cdt_hull, Algorithm::refined}) {
        SCOPED_TRACE(to_string(algorithm));
        std::vector<Asset> reference;
        for (const HullSource& hull : hulls) reference.push_back(bake(hull, algorithm));
        constexpr std::size_t threads = 4;
        std::vector<std::vector<Asset>> baked(threads, std::vector<Asset>(hulls.size()));
        std::vector<std::thread> workers;
        for (std::size_t t = 0; t < threads; ++t)
            workers.emplace_back([&, t] {
                for (std::size_t k = 0; k < hulls.size(); ++k) {
                    const std::size_t h = (k + 3 * t + 1) % hulls.size();
                    baked[t][h] = bake(hulls[h], algorithm);
                }
            });
        for (std::thread& worker : workers) worker.join();
        for (std::size_t t = 0; t < threads; ++t)
            for (std::size_t h = 0; h < hulls.size(); ++h)
                EXPECT_TRUE(same_mesh(reference[h], baked[t][h])) << hulls[h].name << ", thread " << t;
    }
}

} // namespace
} // namespace meko::meshgen
