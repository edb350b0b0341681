// meko_step_cost: steps one fixed world a given number of times and prints nothing else, so that
// an instruction counter (valgrind --tool=callgrind, or perf stat where the machine has counters)
// measures what a step costs exactly, whatever else the machine is doing. Two builds of the
// runtime compared this way show what a change costs a scene that does not use it:
//
//   valgrind --tool=callgrind --callgrind-out-file=/dev/null build/release/bin/meko_step_cost 2000
//
// A second argument, pressure, shape or both, gives every body that body model (runtimes that have
// them): the instructions over the plain world's are the model's cost. `pile` is another world: 60
// of the grids dropped into a box under gravity, body contact and sleeping on (the pile benchmark's
// features), so that contact, islands and sleep are counted too. `render` and `render-kept` count
// RenderGeometryBuilder::update instead of a step: the plain world's 64 untextured bodies, drawn
// with no shape keeping and with perimeter keeping, one update per "step". `implicit` and `xpbd`
// step the plain world with implicit-euler and xpbd instead of symplectic Euler.
//
// The world is BM_UnusedFeature's baseline (runtime_bench.cpp): 64 grids of 8 x 8 particles, 0.1 m
// apart, springs 2000 N/m, weightless, symplectic Euler at 1/240 s, sleeping off, body contact off.
// It uses only API every runtime version has, so the same file builds against an older one.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "meko/asset.hpp"
#include "meko/fixtures/grid_body.hpp"
#include "meko/render_geometry.hpp"
#include "meko/world.hpp"

namespace {

// Sets the body model on runtimes whose BodyDef has one; false on older ones.
template <class Def>
bool set_model(Def& def, bool pressure, bool shape)
{
    if constexpr (requires { def.pressure = 1.0; }) {
        if (pressure) def.pressure = 500.0;
        if (shape) def.shape_stiffness = 0.5;
        return true;
    } else {
        return !pressure && !shape;
    }
}

// Turns body contact off, in either form WorldDef has had (contact.settings.bodies before the
// contact settings were folded into ContactModel).
template <class Contact>
void turn_body_contact_off(Contact& contact)
{
    if constexpr (requires { contact.bodies = false; }) {
        contact.bodies = false;
    } else {
        contact.settings.bodies = false;
    }
}

// 60 grids in 6 rows of 10, dropped into a box 8.4 m wide: they land on the floor and on each
// other, and fall asleep.
void add_pile(meko::World& world, const meko::Asset& asset)
{
    const meko::Vec2 box[] = {{-4.2, 8.0}, {-4.2, 0.0}, {4.2, 0.0}, {4.2, 8.0}};
    world.add_obstacle(box);
    for (int b = 0; b < 60; ++b) {
        meko::BodyDef body;
        body.position = {-3.6 + 0.8 * (b % 10) + 0.05 * (b / 10 % 2), 0.5 + 0.85 * (b / 10)};
        world.add_body(asset, body);
    }
}

// `steps` updates of a render geometry of the world (its bodies bent a little, so that perimeter
// keeping has bends to draw), and a sum of what was drawn.
int render(meko::World& world, long steps)
{
    world.advance(0.05);
    meko::RenderGeometryBuilder builder;
    builder.add_world(world);
    for (long s = 0; s < steps; ++s) builder.update(world);
    double sum = 0.0;
    for (const meko::Vec2 p : builder.geometry().outline) sum += p.x + p.y;
    std::printf("%ld updates, %zu particles, sum of the outlines %.17g\n", steps, world.particle_count(),
                sum);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    const long steps = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 2000;
    const std::string model = argc > 2 ? argv[2] : "plain";
    if (steps < 0 ||
        (model != "plain" && model != "pressure" && model != "shape" && model != "both" && model != "pile" &&
         model != "render" && model != "render-kept" && model != "implicit" && model != "xpbd")) {
        std::fprintf(stderr, "usage: meko_step_cost [STEPS >= 0] "
                             "[plain|pressure|shape|both|pile|render|render-kept|implicit|xpbd]\n");
        return 2;
    }
    const bool pressure = model == "pressure" || model == "both", shape = model == "shape" || model == "both";
    const meko::Asset asset = meko::fixtures::grid_body(meko::fixtures::benchmark_grid(8));
    if (model == "pile") {
        meko::WorldDef pile;
        pile.dt = 1.0 / 240.0;
        meko::World world(pile); // gravity, body contact and sleeping at their defaults: on
        add_pile(world, asset);
        for (long s = 0; s < steps; ++s) world.step();
        double sum = 0.0;
        for (const double y : world.positions_y()) sum += y;
        std::printf("%ld steps, %zu particles, %zu asleep, sum of y %.17g\n", steps, world.particle_count(),
                    world.sleeping_bodies(), sum);
        return 0;
    }
    meko::WorldDef def;
    def.sleeping = false;
    def.gravity = {0.0, 0.0};
    def.dt = 1.0 / 240.0;
    if (model == "implicit") def.integrator = meko::Integrator::implicit_euler;
    if (model == "xpbd") def.integrator = meko::Integrator::xpbd;
    turn_body_contact_off(def.contact);
    meko::World world(def);
    for (int b = 0; b < 64; ++b) {
        meko::BodyDef body;
        body.position = {2.0 * b, 0.0};
        body.rotation = 0.01 * b;
        if (!set_model(body, pressure, shape)) {
            std::fprintf(stderr, "meko_step_cost: this runtime has no body models\n");
            return 2;
        }
        if (model == "render-kept") body.shape_keeping = meko::ShapeKeeping::perimeter;
        world.add_body(asset, body);
    }
    if (model == "render" || model == "render-kept") return render(world, steps);
    for (long s = 0; s < steps; ++s) world.advance(1.0 / 240.0);
    // The final state, so that the steps cannot be optimised away and two builds can be compared.
    double sum = 0.0;
    for (const double x : world.positions_x()) sum += x;
    std::printf("%ld steps, %zu particles, sum of x %.17g\n", steps, world.particle_count(), sum);
    return 0;
}
