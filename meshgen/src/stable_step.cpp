// The largest stable explicit time step of a damped body, and the mode that limits it.
//
// Linearised at rest, the body is M x'' = -K x - C x' with K = sum k u u^T and C = sum c u u^T
// (damping acts along each spring). Symplectic Euler on it amplifies a state by z with
//   [(z - 1)^2 I + h (z - 1) C~ + h^2 z K~] a = 0,   K~ = M^-1/2 K M^-1/2, C~ likewise,
// and a step turns unstable when some z reaches -1, that is when the largest eigenvalue of
// h^2 K~ + 2 h C~ reaches 4. That eigenvalue grows with h, so the largest stable step is the root
// of lambda_max(h^2 K~ + 2 h C~) = 4, found by a fixed point: take the top eigenvector v at h, then
// the h that solves h^2 v^T K~ v + 2 h v^T C~ v = 4 for it. Without damping this is 2 / omega_max.
// The v it ends on is the limiting mode; its two Rayleigh quotients (critical_omega2 and
// critical_damping) give the other integrators' stable steps through meko::stable_step, which the
// runtime also uses after a body's stiffness and damping scales.

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "meko/world.hpp"
#include "quality.hpp"

namespace meko::meshgen {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

// Dense eigen-solve up to this many coordinates, Lanczos (Spectra) beyond.
constexpr Eigen::Index dense_coordinates = 200;

struct Coefficients {
    double stiffness = 0.0, damping = 0.0;
};

// With the stretch-limit flag a spring's stiffer (and more damped) stretch coefficients bound the step.
Coefficients spring_coefficients(const Asset& asset, const AssetSpring& s)
{
    const bool limited = (asset.features & feature::stretch_limit) != 0;
    if (!limited) return {s.stiffness, s.damping};
    return {std::max(s.stiffness, s.stretch_stiffness), std::max(s.damping, s.stretch_damping)};
}

// M^-1/2 A M^-1/2 with A = sum a_s u u^T over springs (a_s the stiffness or the damping). The
// scaling keeps the matrix symmetric with the eigenvalues of M^-1 A.
Sparse scaled_spring_matrix(const Asset& asset, bool damping)
{
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(asset.springs.size() * 16);
    for (const AssetSpring& s : asset.springs) {
        const Vec2 d = asset.positions[s.i] - asset.positions[s.j];
        const Vec2 u = d / length(d);
        const Coefficients c = spring_coefficients(asset, s);
        const double a = damping ? c.damping : c.stiffness;
        const double uu[2][2] = {{u.x * u.x, u.x * u.y}, {u.x * u.y, u.y * u.y}};
        const std::uint32_t ends[2] = {s.i, s.j};
        for (int p = 0; p < 2; ++p) {
            for (int q = 0; q < 2; ++q) {
                const double sign = p == q ? 1.0 : -1.0;
                const double scale = a * sign / std::sqrt(asset.masses[ends[p]] * asset.masses[ends[q]]);
                for (int r = 0; r < 2; ++r)
                    for (int c2 = 0; c2 < 2; ++c2)
                        entries.emplace_back(2 * ends[p] + r, 2 * ends[q] + c2, scale * uu[r][c2]);
            }
        }
    }
    const auto n = static_cast<Eigen::Index>(2 * asset.positions.size());
    Sparse m(n, n);
    m.setFromTriplets(entries.begin(), entries.end());
    return m;
}

// The unit eigenvector of the largest eigenvalue of a symmetric matrix.
Eigen::VectorXd top_eigenvector(const Sparse& a)
{
    if (a.rows() <= dense_coordinates) {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver{Eigen::MatrixXd(a)};
        return solver.eigenvectors().col(a.rows() - 1);
    }
    Spectra::SparseSymMatProd<double> product(a);
    Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> solver(product, 1,
                                                                     std::min<Eigen::Index>(40, a.rows()));
    solver.init();
    solver.compute(Spectra::SortRule::LargestAlge, 2000, 1e-10);
    if (solver.info() != Spectra::CompInfo::Successful)
        throw std::runtime_error("meshgen: largest eigenvalue of the step matrix did not converge");
    return solver.eigenvectors().col(0);
}

// The largest h with h^2 omega2 + 2 h damping <= 4 (symplectic Euler on one damped mode).
double symplectic_step(double omega2, double damping)
{
    return 4.0 / (damping + std::sqrt(damping * damping + 4.0 * omega2));
}

} // namespace

void measure_stable_step(const Asset& asset, QualityMetrics& metrics)
{
    metrics.stable_dt = metrics.critical_omega2 = metrics.critical_damping = 0.0;
    if (asset.springs.empty()) return;
    const Sparse k = scaled_spring_matrix(asset, false);
    const Sparse c = scaled_spring_matrix(asset, true);
    // Start from the undamped bound and iterate: a handful of steps pins h to 1e-9.
    double h = 0.0;
    Eigen::VectorXd v = top_eigenvector(k);
    for (int it = 0; it < 30; ++it) {
        const double omega2 = v.dot(k * v);
        const double damping = v.dot(c * v);
        if (!(omega2 > 0.0 || damping > 0.0)) return; // no spring has a coefficient: no bound
        const double next = symplectic_step(omega2, damping);
        metrics.critical_omega2 = omega2;
        metrics.critical_damping = damping;
        if (std::abs(next - h) <= 1e-9 * next) break;
        h = next;
        v = top_eigenvector(Sparse(h * h * k + 2.0 * h * c));
    }
    metrics.stable_dt =
        meko::stable_step(Integrator::symplectic_euler, metrics.critical_omega2, metrics.critical_damping);
}

double stable_time_step(const Asset& asset)
{
    QualityMetrics metrics;
    measure_stable_step(asset, metrics);
    return metrics.stable_dt;
}

} // namespace meko::meshgen
