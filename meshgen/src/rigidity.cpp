// Floppy modes from the rank of the rigidity matrix R (one row per spring, unit direction
// entries): R v = 0 are the motions that stretch no spring to first order.

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <Eigen/SparseQR>

#include <vector>

#include "quality.hpp"

namespace meko::meshgen {
namespace {

// Singular directions below this fraction of the largest pivot count as zero.
constexpr double rank_tolerance = 1e-9;
// The same for R^T R, whose pivots are squared singular values; kept above rounding noise (1e-16).
constexpr double gram_rank_tolerance = 1e-12;
// Dense factorisation up to this many columns (2 per particle); sparse QR beyond.
constexpr Eigen::Index dense_columns = 1200;

std::vector<Eigen::Triplet<double>> rigidity_entries(const Asset& asset)
{
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(asset.springs.size() * 4);
    for (std::size_t row = 0; row < asset.springs.size(); ++row) {
        const AssetSpring& s = asset.springs[row];
        const Vec2 d = asset.positions[s.i] - asset.positions[s.j];
        const Vec2 u = d / length(d);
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

} // namespace

std::int32_t floppy_modes(const Asset& asset)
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

} // namespace meko::meshgen
