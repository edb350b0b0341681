#include "spring_mesh.hpp"

#include <algorithm>
#include <tuple>
#include <utility>

namespace meko::meshgen {

void put_springs_in_canonical_order(SpringMesh& mesh)
{
    const auto hull_end = std::find_if(mesh.springs.begin(), mesh.springs.end(),
                                       [](const MeshSpring& s) { return s.kind != SpringKind::hull; });
    for (auto s = hull_end; s != mesh.springs.end(); ++s)
        if (s->i > s->j) std::swap(s->i, s->j);
    std::sort(hull_end, mesh.springs.end(), [](const MeshSpring& a, const MeshSpring& b) {
        return std::tuple(a.kind, a.i, a.j) < std::tuple(b.kind, b.i, b.j);
    });
}

} // namespace meko::meshgen
