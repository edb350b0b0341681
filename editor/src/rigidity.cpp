#include "rigidity.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace meko::editor {
namespace {

// Unit direction of a spring, or zero for a degenerate one (it constrains nothing).
Vec2 springDirection(std::span<const Vec2> positions, const AssetSpring& spring)
{
    const Vec2 d = positions[spring.i] - positions[spring.j];
    const double len = length(d);
    return len > 0.0 ? d / len : Vec2{};
}

Eigen::MatrixXd rigidMotions(std::span<const Vec2> positions)
{
    const Eigen::Index n = static_cast<Eigen::Index>(positions.size());
    Vec2 centre;
    for (Vec2 p : positions) centre += p;
    centre = centre / static_cast<double>(positions.size());
    Eigen::MatrixXd motions = Eigen::MatrixXd::Zero(2 * n, 3);
    for (Eigen::Index k = 0; k < n; ++k) {
        const Vec2 r = positions[static_cast<std::size_t>(k)] - centre;
        motions(2 * k, 0) = 1.0;
        motions(2 * k + 1, 1) = 1.0;
        motions(2 * k, 2) = -r.y;
        motions(2 * k + 1, 2) = r.x;
    }
    // Orthonormal basis of the rigid motions (the rotation column vanishes for one particle).
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(motions);
    const Eigen::Index rank = n == 1 ? 2 : 3;
    return qr.householderQ() * Eigen::MatrixXd::Identity(2 * n, rank);
}

} // namespace

RigidityAnalysis analyseRigidity(std::span<const Vec2> positions, std::span<const AssetSpring> springs)
{
    RigidityAnalysis analysis;
    const Eigen::Index n = static_cast<Eigen::Index>(positions.size());
    if (n < 2) return analysis;
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    for (const AssetSpring& spring : springs) {
        const Vec2 u = springDirection(positions, spring);
        const Eigen::Index i = 2 * static_cast<Eigen::Index>(spring.i);
        const Eigen::Index j = 2 * static_cast<Eigen::Index>(spring.j);
        Eigen::VectorXd row = Eigen::VectorXd::Zero(2 * n);
        row(i) = u.x;
        row(i + 1) = u.y;
        row(j) = -u.x;
        row(j + 1) = -u.y;
        gram.selfadjointView<Eigen::Lower>().rankUpdate(row);
    }
    gram = gram.selfadjointView<Eigen::Lower>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
    const Eigen::VectorXd& values = solver.eigenvalues();
    // Eigenvalues of R^T R are squared singular values of R; the tolerance is relative to the largest.
    const double tolerance = 1e-10 * std::max(1.0, values.maxCoeff());
    Eigen::Index nullity = 0;
    while (nullity < values.size() && values(nullity) <= tolerance) ++nullity;
    const Eigen::MatrixXd rigid = rigidMotions(positions);
    analysis.floppyModes = static_cast<int>(std::max<Eigen::Index>(0, nullity - rigid.cols()));
    if (analysis.floppyModes == 0) return analysis;

    const Eigen::MatrixXd null = solver.eigenvectors().leftCols(nullity);
    const Eigen::MatrixXd deformations = null - rigid * (rigid.transpose() * null);
    Eigen::Index best = 0;
    deformations.colwise().norm().maxCoeff(&best);
    const Eigen::VectorXd mode = deformations.col(best);
    double largest = 0.0;
    analysis.mode.resize(positions.size());
    for (Eigen::Index k = 0; k < n; ++k) {
        analysis.mode[static_cast<std::size_t>(k)] = {mode(2 * k), mode(2 * k + 1)};
        largest = std::max(largest, std::hypot(mode(2 * k), mode(2 * k + 1)));
    }
    for (Vec2& v : analysis.mode) v = v / largest;
    return analysis;
}

double rigidityResidual(std::span<const Vec2> positions, std::span<const AssetSpring> springs,
                        std::span<const Vec2> velocity)
{
    double residual = 0.0;
    double norm = 0.0;
    for (const AssetSpring& spring : springs) {
        const double rate = dot(springDirection(positions, spring), velocity[spring.i] - velocity[spring.j]);
        residual += rate * rate;
    }
    for (Vec2 v : velocity) norm += length_squared(v);
    return norm > 0.0 ? std::sqrt(residual / norm) : 0.0;
}

} // namespace meko::editor
