#include <array>
#include <utility>

#include "meko/world_def.hpp"

namespace meko {
namespace {

template <typename Enum, std::size_t N>
const char* name_of(const std::array<std::pair<Enum, const char*>, N>& names, Enum value)
{
    for (const auto& [v, name] : names)
        if (v == value) return name;
    return "unknown";
}

template <typename Enum, std::size_t N>
std::optional<Enum> parse_name(const std::array<std::pair<Enum, const char*>, N>& names,
                               std::string_view text)
{
    for (const auto& [v, name] : names)
        if (text == name) return v;
    return std::nullopt;
}

constexpr std::array<std::pair<ShapeKeeping, const char*>, 3> shape_keeping_names{{
    {ShapeKeeping::none, "none"},
    {ShapeKeeping::perimeter, "perimeter"},
    {ShapeKeeping::area, "area"},
}};
constexpr std::array<std::pair<Integrator, const char*>, 8> integrator_names{{
    {Integrator::paper_euler, "paper-euler"},
    {Integrator::euler, "euler"},
    {Integrator::symplectic_euler, "symplectic-euler"},
    {Integrator::verlet, "verlet"},
    {Integrator::rk2, "rk2"},
    {Integrator::rk4, "rk4"},
    {Integrator::implicit_euler, "implicit-euler"},
    {Integrator::xpbd, "xpbd"},
}};
constexpr std::array<std::pair<TimeStepping, const char*>, 2> time_stepping_names{{
    {TimeStepping::fixed, "fixed"},
    {TimeStepping::variable, "variable"},
}};

} // namespace

const char* to_string(ShapeKeeping value)
{
    return name_of(shape_keeping_names, value);
}
const char* to_string(Integrator value)
{
    return name_of(integrator_names, value);
}
const char* to_string(TimeStepping value)
{
    return name_of(time_stepping_names, value);
}
std::optional<ShapeKeeping> parse_shape_keeping(std::string_view name)
{
    return parse_name(shape_keeping_names, name);
}
std::optional<Integrator> parse_integrator(std::string_view name)
{
    return parse_name(integrator_names, name);
}
std::optional<TimeStepping> parse_time_stepping(std::string_view name)
{
    return parse_name(time_stepping_names, name);
}

std::span<const Integrator> all_integrators()
{
    static constexpr auto integrators = [] {
        std::array<Integrator, integrator_names.size()> list{};
        for (std::size_t k = 0; k < list.size(); ++k) list[k] = integrator_names[k].first;
        return list;
    }();
    return integrators;
}

} // namespace meko
