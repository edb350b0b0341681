// Floppy modes: 2V - 3 - rank of the rigidity matrix R (one row per spring, unit direction
// entries), R v = 0 being the motions that stretch no spring to first order. The rank is counted
// combinatorially by the pebble game, which gives it for generic placements; where particles are
// collinear in a way that can lower it (overlapping springs at a particle, or all of a particle's
// springs on one line) the numeric rank of R decides instead. The motions themselves, which only
// the editor's animation needs, come from an eigen decomposition of R^T R.

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <Eigen/SparseQR>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "meko/meshgen/floppy_modes.hpp"
#include "pebble_game.hpp"
#include "quality.hpp"
#include "rigidity.hpp"

namespace meko::meshgen {
namespace {

// Singular directions below this fraction of the largest pivot count as zero.
constexpr double rank_tolerance = 1e-9;
// The same for R^T R, whose pivots are squared singular values; kept above rounding noise (1e-16).
constexpr double gram_rank_tolerance = 1e-12;
// Dense factorisation up to this many columns (2 per particle); sparse QR beyond.
constexpr Eigen::Index dense_columns = 1200;

// Unit direction of a spring from j to i; zero for a zero-length spring, whose row of R would be
// undefined: to first order it constrains nothing.
Vec2 spring_direction(const Asset& asset, const AssetSpring& s)
{
    const Vec2 d = asset.positions[s.i] - asset.positions[s.j];
    const double len = length(d);
    return len > 0.0 ? d / len : Vec2{};
}

std::vector<Eigen::Triplet<double>> rigidity_entries(const Asset& asset)
{
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(asset.springs.size() * 4);
    for (std::size_t row = 0; row < asset.springs.size(); ++row) {
        const AssetSpring& s = asset.springs[row];
        const Vec2 u = spring_direction(asset, s);
        const auto r = static_cast<Eigen::Index>(row);
        entries.emplace_back(r, 2 * s.i, u.x);
        entries.emplace_back(r, 2 * s.i + 1, u.y);
        entries.emplace_back(r, 2 * s.j, -u.x);
        entries.emplace_back(r, 2 * s.j + 1, -u.y);
    }
    return entries;
}

Eigen::Index dense_rank(const Eigen::MatrixXd& m, double tolerance)
{
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
    qr.setThreshold(tolerance);
    return qr.rank();
}

// Directions closer than this (|sin| of the angle between them) count as parallel.
constexpr double parallel_tolerance = 1e-9;

bool parallel(Vec2 a, Vec2 b)
{
    return std::abs(cross(a, b)) <= parallel_tolerance * length(a) * length(b);
}

// Whether the springs at one particle, given by their directions, overlap (two in the same
// direction) or all lie on one line.
bool degenerate_fan(std::span<const Vec2> directions)
{
    bool all_on_a_line = directions.size() >= 2;
    for (std::size_t a = 0; a < directions.size(); ++a) {
        if (!parallel(directions[a], directions[0])) all_on_a_line = false;
        for (std::size_t b = a + 1; b < directions.size(); ++b)
            if (dot(directions[a], directions[b]) > 0.0 && parallel(directions[a], directions[b]))
                return true;
    }
    return all_on_a_line;
}

} // namespace

bool has_degenerate_placement(const Asset& asset)
{
    std::vector<std::vector<Vec2>> fans(asset.positions.size());
    for (const AssetSpring& s : asset.springs) {
        const Vec2 d = asset.positions[s.j] - asset.positions[s.i];
        if (length(d) == 0.0) return true;
        fans[s.i].push_back(d);
        fans[s.j].push_back(-d);
    }
    // Sorted by angle, overlapping springs are neighbours; a fan is checked pairwise only when small.
    for (std::vector<Vec2>& fan : fans) {
        if (fan.size() <= 16) {
            if (degenerate_fan(fan)) return true;
            continue;
        }
        std::sort(fan.begin(), fan.end(),
                  [](Vec2 a, Vec2 b) { return std::atan2(a.y, a.x) < std::atan2(b.y, b.x); });
        bool all_on_a_line = true;
        for (std::size_t k = 0; k < fan.size(); ++k) {
            const Vec2 next = fan[(k + 1) % fan.size()];
            if (dot(fan[k], next) > 0.0 && parallel(fan[k], next)) return true;
            if (!parallel(fan[k], fan[0])) all_on_a_line = false;
        }
        if (all_on_a_line) return true;
    }
    return false;
}

std::int32_t generic_floppy_modes(const Asset& asset)
{
    std::vector<std::pair<std::uint32_t, std::uint32_t>> springs;
    springs.reserve(asset.springs.size());
    for (const AssetSpring& s : asset.springs) springs.emplace_back(s.i, s.j);
    const std::size_t rank = independent_springs(asset.positions.size(), springs);
    return static_cast<std::int32_t>(2 * asset.positions.size()) - 3 - static_cast<std::int32_t>(rank);
}

std::int32_t floppy_modes(const Asset& asset)
{
    return has_degenerate_placement(asset) ? numeric_floppy_modes(asset) : generic_floppy_modes(asset);
}

std::int32_t numeric_floppy_modes(const Asset& asset)
{
    const auto columns = static_cast<Eigen::Index>(2 * asset.positions.size());
    const auto rows = static_cast<Eigen::Index>(asset.springs.size());
    Eigen::SparseMatrix<double> r(rows, columns);
    const auto entries = rigidity_entries(asset);
    r.setFromTriplets(entries.begin(), entries.end());
    Eigen::Index rank = 0;
    if (rows > 3 * columns) {
        // Many more springs than coordinates (all-pairs): rank(R) = rank(R^T R), a small square
        // matrix.
        const Eigen::MatrixXd gram = Eigen::MatrixXd(r.transpose() * r);
        rank = dense_rank(gram, gram_rank_tolerance);
    } else if (columns <= dense_columns) {
        rank = dense_rank(Eigen::MatrixXd(r), rank_tolerance);
    } else {
        r.makeCompressed();
        Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr;
        // Rows are unit vectors, so column norms are O(1) and an absolute threshold is relative.
        qr.setPivotThreshold(rank_tolerance);
        qr.compute(r);
        rank = qr.rank();
    }
    return static_cast<std::int32_t>(columns - 3 - rank);
}

namespace {

// The rigid motions as orthonormal columns: the two translations and the rotation about the
// centroid, which are orthogonal to each other; the rotation is left out when every particle sits
// at the centroid (it moves nothing).
Eigen::MatrixXd rigid_motions(const Asset& asset)
{
    const auto n = static_cast<Eigen::Index>(asset.positions.size());
    Vec2 centre;
    for (Vec2 p : asset.positions) centre += p;
    centre = centre / static_cast<double>(n);
    Eigen::MatrixXd motions = Eigen::MatrixXd::Zero(2 * n, 3);
    for (Eigen::Index k = 0; k < n; ++k) {
        const Vec2 r = asset.positions[static_cast<std::size_t>(k)] - centre;
        motions(2 * k, 0) = 1.0;
        motions(2 * k + 1, 1) = 1.0;
        motions(2 * k, 2) = -r.y;
        motions(2 * k + 1, 2) = r.x;
    }
    const double turning = motions.col(2).norm();
    motions.leftCols(2) /= std::sqrt(static_cast<double>(n));
    if (turning == 0.0) return motions.leftCols(2);
    motions.col(2) /= turning;
    return motions;
}

// The `count` floppy motions: the eigenvectors of the smallest eigenvalues of R^T R once the rigid
// motions, also in its null space, are lifted above every other eigenvalue (by the trace, which
// bounds them), so that what is left near zero is the deformations alone.
Eigen::MatrixXd floppy_motions(const Asset& asset, Eigen::Index count)
{
    const auto columns = static_cast<Eigen::Index>(2 * asset.positions.size());
    Eigen::SparseMatrix<double> r(static_cast<Eigen::Index>(asset.springs.size()), columns);
    const auto entries = rigidity_entries(asset);
    r.setFromTriplets(entries.begin(), entries.end());
    Eigen::MatrixXd gram = Eigen::MatrixXd(r.transpose() * r);
    const Eigen::MatrixXd rigid = rigid_motions(asset);
    gram += (gram.trace() + 1.0) * rigid * rigid.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
    return solver.eigenvectors().leftCols(std::min(count, columns - rigid.cols()));
}

std::vector<Vec2> per_particle(const Eigen::VectorXd& motion)
{
    std::vector<Vec2> velocities(static_cast<std::size_t>(motion.size() / 2));
    for (std::size_t k = 0; k < velocities.size(); ++k) {
        const auto at = static_cast<Eigen::Index>(2 * k);
        velocities[k] = {motion(at), motion(at + 1)};
    }
    return velocities;
}

} // namespace

FloppyModes analyse_floppy_modes(const Asset& asset, FloppyMotions motions)
{
    FloppyModes modes;
    modes.count = std::max(0, floppy_modes(asset));
    if (motions == FloppyMotions::skip || modes.count == 0) return modes;
    const Eigen::MatrixXd basis = floppy_motions(asset, modes.count);
    for (Eigen::Index c = 0; c < basis.cols(); ++c) modes.motions.push_back(per_particle(basis.col(c)));
    return modes;
}

} // namespace meko::meshgen
