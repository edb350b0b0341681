#include "integration/integrator_scratch.hpp"

#include "world/capacity.hpp"

namespace meko {
void IntegratorScratch::resize(Integrator integrator, std::size_t n, std::size_t springs)
{
    for (auto* v : {&x0, &y0, &ax, &ay}) v->resize(n, 0.0);
    if (integrator == Integrator::rk2 || integrator == Integrator::rk4 || integrator == Integrator::verlet) {
        for (auto* v : {&sx, &sy, &svx, &svy}) v->resize(n, 0.0);
    }
    if (integrator == Integrator::xpbd) {
        for (auto* v : {&sx, &sy}) v->resize(n, 0.0); // each particle's displacement over the step
    }
    if (integrator == Integrator::implicit_euler) {
        for (auto* v : {&dvx, &dvy}) v->resize(n, 0.0);
        cg.resize(6 * n, 0.0);
        cg_diagonal.resize(3 * n, 0.0);
        spring_blocks.resize(4 * springs, 0.0);
    }
    if (integrator == Integrator::rk4) {
        for (auto* v : {&kx, &ky, &kvx, &kvy}) v->resize(n, 0.0);
    }
}

void IntegratorScratch::erase(std::size_t first, std::size_t count, std::size_t first_spring,
                              std::size_t springs)
{
    for (auto* v : {&x0, &y0, &sx, &sy, &svx, &svy, &kx, &ky, &kvx, &kvy, &ax, &ay, &dvx, &dvy})
        erase_entries(*v, first, count, 1);
    erase_entries(cg, first, count, 6);
    erase_entries(cg_diagonal, first, count, 3);
    erase_entries(spring_blocks, first_spring, springs, 4);
}

} // namespace meko
