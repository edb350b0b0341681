// The largest stable explicit time step: symplectic Euler on x'' = -omega^2 x is stable while
// omega dt < 2, so dt = 2 / omega_max with omega_max^2 the largest eigenvalue of M^-1 K.

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "quality.hpp"

namespace meko::meshgen {
namespace {

// Dense eigen-solve up to this many coordinates, Lanczos (Spectra) beyond.
constexpr Eigen::Index dense_coordinates = 600;

double spring_stiffness(const Asset& asset, const AssetSpring& s)
{
    const bool limited = (asset.features & feature::stretch_limit) != 0;
    return limited ? std::max(s.stiffness, s.stretch_stiffness) : s.stiffness;
}

// M^-1/2 K M^-1/2 with K the stiffness at rest: each spring adds k u u^T blocks (no tension at
// rest, so no geometric term). The scaling keeps the matrix symmetric with M^-1 K's eigenvalues.
Eigen::SparseMatrix<double> scaled_stiffness(const Asset& asset)
{
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(asset.springs.size() * 16);
    for (const AssetSpring& s : asset.springs) {
        const Vec2 d = asset.positions[s.i] - asset.positions[s.j];
        const Vec2 u = d / length(d);
        const double k = spring_stiffness(asset, s);
        const double uu[2][2] = {{u.x * u.x, u.x * u.y}, {u.x * u.y, u.y * u.y}};
        const std::uint32_t ends[2] = {s.i, s.j};
        for (int a = 0; a < 2; ++a) {
            for (int b = 0; b < 2; ++b) {
                const double sign = a == b ? 1.0 : -1.0;
                const double scale = k * sign / std::sqrt(asset.masses[ends[a]] * asset.masses[ends[b]]);
                for (int r = 0; r < 2; ++r)
                    for (int c = 0; c < 2; ++c)
                        entries.emplace_back(2 * ends[a] + r, 2 * ends[b] + c, scale * uu[r][c]);
            }
        }
    }
    const auto n = static_cast<Eigen::Index>(2 * asset.positions.size());
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    return a;
}

double largest_eigenvalue(const Eigen::SparseMatrix<double>& a)
{
    if (a.rows() <= dense_coordinates) {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(Eigen::MatrixXd(a),
                                                                    Eigen::EigenvaluesOnly);
        return solver.eigenvalues().maxCoeff();
    }
    Spectra::SparseSymMatProd<double> product(a);
    Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> solver(product, 1,
                                                                     std::min<Eigen::Index>(40, a.rows()));
    solver.init();
    solver.compute(Spectra::SortRule::LargestAlge, 2000, 1e-9);
    if (solver.info() != Spectra::CompInfo::Successful)
        throw std::runtime_error("meshgen: largest eigenvalue of M^-1 K did not converge");
    return solver.eigenvalues()(0);
}

} // namespace

double stable_time_step(const Asset& asset)
{
    if (asset.springs.empty()) return 0.0;
    const double omega2 = largest_eigenvalue(scaled_stiffness(asset));
    // 0 means no bound: no spring has stiffness.
    return omega2 > 0.0 ? 2.0 / std::sqrt(omega2) : 0.0;
}

} // namespace meko::meshgen
