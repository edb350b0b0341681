// Callgrind driver for the broad-phase comparison (compare.sh): builds the terrain of
// BM_CollisionPerParticle with argv[1] segments (build()) and resolves the same 1,024 falling
// particle moves 10 times (run()), so instruction counts per function are repeatable.
#include "meko/internal/collision.hpp"
#include "meko/obstacle.hpp"
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

std::vector<meko::Vec2> terrain(int segments)
{
    std::vector<meko::Vec2> points;
    for (int k = 0; k <= segments; ++k) {
        const double x = -50.0 + 100.0 * k / segments;
        points.push_back({x, 2.0 * std::sin(x / 7.0) + 0.5 * std::sin(x / 1.3) + 0.1 * std::sin(x * 3.1)});
    }
    return points;
}
double height(const std::vector<meko::Vec2>& p, double x)
{
    std::size_t k = 1;
    while (k + 1 < p.size() && p[k].x < x) ++k;
    return p[k - 1].y + (p[k].y - p[k - 1].y) * (x - p[k - 1].x) / (p[k].x - p[k - 1].x);
}
__attribute__((noinline)) meko::Obstacles build(const std::vector<meko::Vec2>& t)
{
    meko::Obstacles o;
    o.add_polyline(t);
    return o;
}
__attribute__((noinline)) double run(const meko::Obstacles& o, const std::vector<meko::Vec2>& from,
                                     const std::vector<meko::Vec2>& vel)
{
    const meko::ContactModel model;
    double sum = 0;
    for (int rep = 0; rep < 10; ++rep)
        for (std::size_t k = 0; k < from.size(); ++k) {
            const auto m = meko::resolve_particle_move(o, model, from[k], from[k] + vel[k] / 60.0, vel[k],
                                                       from[k] + meko::Vec2{0, 0.5});
            sum += m.position.y + m.bounces;
        }
    return sum;
}
int main(int argc, char** argv)
{
    const int segments = std::atoi(argv[1]);
    const auto t = terrain(segments);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> along(-49.9, 49.9), unit(0.0, 1.0);
    std::vector<meko::Vec2> from(1024), vel(1024);
    for (std::size_t k = 0; k < from.size(); ++k) {
        const double x = along(random);
        from[k] = {x, height(t, x) + 0.1 * unit(random)};
        vel[k] = {4.0 * unit(random) - 2.0, -6.0 * unit(random)};
    }
    const meko::Obstacles o = build(t);
    std::printf("%d %g\n", segments, run(o, from, vel));
}
