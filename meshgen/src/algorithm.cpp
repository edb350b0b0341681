#include <array>

#include "meko/meshgen/meshgen.hpp"

namespace meko::meshgen {
namespace {

constexpr std::array algorithms{Algorithm::greedy, Algorithm::cdt, Algorithm::cdt_hull, Algorithm::refined,
                                Algorithm::all_pairs};
constexpr std::array greedy_finishes{GreedyFinish::none, GreedyFinish::greedy, GreedyFinish::cdt};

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

const char* to_string(GreedyFinish finish)
{
    switch (finish) {
    case GreedyFinish::none: return "none";
    case GreedyFinish::greedy: return "greedy";
    case GreedyFinish::cdt: return "cdt";
    }
    return "unknown";
}

std::optional<GreedyFinish> parse_greedy_finish(std::string_view name)
{
    for (GreedyFinish f : greedy_finishes)
        if (name == to_string(f)) return f;
    return std::nullopt;
}

} // namespace meko::meshgen
