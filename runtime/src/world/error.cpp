#include "meko/error.hpp"

namespace meko {
namespace {

std::string compose(const std::string& source, const std::string& field, const std::string& problem)
{
    std::string line;
    if (!source.empty()) line += source + ": ";
    if (!field.empty()) line += field + ": ";
    return line + problem;
}

} // namespace

Error::Error(std::string source, std::string field, std::string problem)
    : std::runtime_error(compose(source, field, problem)), mSource(std::move(source)),
      mField(std::move(field)), mProblem(std::move(problem))
{
}

} // namespace meko
