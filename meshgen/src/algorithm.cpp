#include <array>

#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen {
namespace {

constexpr std::array algorithms{Algorithm::greedy, Algorithm::cdt, Algorithm::cdt_hull, Algorithm::refined,
                                Algorithm::all_pairs};

} // namespace

const char* to_string(Algorithm algorithm)
{
    switch (algorithm) {
    case Algorithm::greedy: return "greedy";
    case Algorithm::cdt: return "cdt";
    case Algorithm::cdt_hull: return "cdt-hull";
    case Algorithm::refined: return "refined";
    case Algorithm::all_pairs: return "all-pairs";
    }
    return "unknown";
}

std::optional<Algorithm> parse_algorithm(std::string_view name)
{
    for (Algorithm a : algorithms)
        if (name == to_string(a)) return a;
    return std::nullopt;
}

std::span<const Algorithm> all_algorithms()
{
    return algorithms;
}

} // namespace meko::meshgen
