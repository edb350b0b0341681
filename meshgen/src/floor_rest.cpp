// A body at rest on a floor: the particles' positions that minimise the springs' energy plus the
// weight's, with the floor's contact and Coulomb friction (the world's default coefficient).
//
// Each particle is free, stuck (on the floor, held where it landed) or sliding (on the floor, free
// along it against a friction force mu N). Newton's method on the energy, with sliding particles'
// friction as a constant force: each spring contributes k u u^T and its geometric term
// k (l - L) / l (I - u u^T) (while that keeps the matrix positive definite; else compressed
// springs' terms are dropped), a backtracking line search keeps the energy falling, and a step stops
// where a free particle first reaches the floor, which then sticks there. Once in equilibrium, a
// particle on the floor that the springs pull up leaves it, a stuck one whose tangential force
// passes mu N slides, and sliding ones' friction is brought to mu N again; repeat until nothing
// changes. A small mass-weighted regularisation keeps the one free rotation of a body standing on
// one point solvable; steps are bounded, so it tips onto a second point as a real one would. The
// sag is measured as a user sees it: the height lost, against the rest shape's height turned by the
// body's best-fit rotation.

#include "floor_rest.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "meko/world_def.hpp"
#include "polygon.hpp"

namespace meko::meshgen {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

constexpr int max_newton_steps = 400;
constexpr int max_contact_rounds = 60;
constexpr int max_searches = 24; // floor solves per stiffness search
constexpr int max_unrested = 4;  // solves in a row that find no rest before the search gives up

enum class Contact : unsigned char { free, stuck, sliding };

struct Problem {
    const Asset& asset;
    double scale = 1.0;
    double floor = 0.0;
    double height = 0.0;
    double weight = 0.0; // total weight (N)
    bool stretch_limit = false;
    double friction = ContactModel{}.friction;
};

struct State {
    std::vector<Vec2> x;
    std::vector<Contact> contact;
    std::vector<double> friction; // sliding particles: the floor's tangential force on them (N)
};

// Where each coordinate goes in the Newton system, -1 where it is fixed.
struct Numbering {
    std::vector<int> x, y;
    int count = 0;
};

double spring_stiffness(const Problem& p, const AssetSpring& s, double l)
{
    const bool stretched = l > s.rest_length;
    return p.scale * (p.stretch_limit && stretched ? s.stretch_stiffness : s.stiffness);
}

double energy(const Problem& p, const State& state, const std::vector<Vec2>& x)
{
    double e = 0.0;
    for (const AssetSpring& s : p.asset.springs) {
        const double l = length(x[s.j] - x[s.i]);
        e += 0.5 * spring_stiffness(p, s, l) * (l - s.rest_length) * (l - s.rest_length);
    }
    for (std::size_t i = 0; i < x.size(); ++i)
        e += p.asset.masses[i] * standard_gravity * x[i].y - state.friction[i] * x[i].x;
    return e;
}

// The energy's gradient: minus the net force on each particle, the floor's normal force excluded.
std::vector<Vec2> gradient(const Problem& p, const State& state)
{
    std::vector<Vec2> g(state.x.size());
    for (std::size_t i = 0; i < g.size(); ++i)
        g[i] = {-state.friction[i], p.asset.masses[i] * standard_gravity};
    for (const AssetSpring& s : p.asset.springs) {
        const Vec2 d = state.x[s.j] - state.x[s.i];
        const double l = length(d);
        if (!(l > 0.0)) continue;
        const Vec2 f = d * (spring_stiffness(p, s, l) * (l - s.rest_length) / l);
        g[s.i] -= f;
        g[s.j] += f;
    }
    return g;
}

Numbering numbering(const State& state)
{
    Numbering n{std::vector<int>(state.x.size(), -1), std::vector<int>(state.x.size(), -1), 0};
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        if (state.contact[i] != Contact::stuck) n.x[i] = n.count++;
        if (state.contact[i] == Contact::free) n.y[i] = n.count++;
    }
    return n;
}

// The energy's Hessian over the free coordinates; `exact` keeps compressed springs' (negative)
// geometric terms, else they are dropped so the matrix stays positive semi-definite.
Sparse hessian(const Problem& p, const State& state, const Numbering& n, bool exact)
{
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(p.asset.springs.size() * 16 + static_cast<std::size_t>(n.count));
    double largest = 0.0;
    for (const AssetSpring& s : p.asset.springs) {
        const Vec2 d = state.x[s.j] - state.x[s.i];
        const double l = length(d);
        if (!(l > 0.0)) continue;
        const double k = spring_stiffness(p, s, l);
        const Vec2 u = d / l;
        const double strain_term = k * (l - s.rest_length) / l;
        const double geometric = exact ? strain_term : std::max(0.0, strain_term);
        const double block[2][2] = {
            {k * u.x * u.x + geometric * (1.0 - u.x * u.x), (k - geometric) * u.x * u.y},
            {(k - geometric) * u.x * u.y, k * u.y * u.y + geometric * (1.0 - u.y * u.y)}};
        largest = std::max(largest, k);
        const std::uint32_t ends[2] = {s.i, s.j};
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) {
                const int rows[2] = {n.x[ends[a]], n.y[ends[a]]};
                const int cols[2] = {n.x[ends[b]], n.y[ends[b]]};
                const double sign = a == b ? 1.0 : -1.0;
                for (int r = 0; r < 2; ++r)
                    for (int c = 0; c < 2; ++c)
                        if (rows[r] >= 0 && cols[c] >= 0)
                            entries.emplace_back(rows[r], cols[c], sign * block[r][c]);
            }
    }
    double heaviest = 0.0;
    for (double m : p.asset.masses) heaviest = std::max(heaviest, m);
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        const double reg = 1e-9 * largest * p.asset.masses[i] / heaviest;
        if (n.x[i] >= 0) entries.emplace_back(n.x[i], n.x[i], reg);
        if (n.y[i] >= 0) entries.emplace_back(n.y[i], n.y[i], reg);
    }
    Sparse h(n.count, n.count);
    h.setFromTriplets(entries.begin(), entries.end());
    return h;
}

// Minus the gradient over the free coordinates (the Newton system's right-hand side); returns its
// largest magnitude.
double free_force(const State& state, const Numbering& n, const std::vector<Vec2>& g, Eigen::VectorXd& rhs)
{
    rhs.resize(n.count);
    double largest = 0.0;
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        if (n.x[i] >= 0) largest = std::max(largest, std::abs(rhs[n.x[i]] = -g[i].x));
        if (n.y[i] >= 0) largest = std::max(largest, std::abs(rhs[n.y[i]] = -g[i].y));
    }
    return largest;
}

enum class Step { moved, landed, done };

// The largest fraction of `step` before a free particle reaches the floor, and which one does.
double fraction_to_floor(const Problem& p, const State& state, const Numbering& n,
                         const Eigen::VectorXd& step, std::size_t& lands)
{
    double to_floor = 1.0;
    lands = state.x.size();
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        if (n.y[i] < 0 || step[n.y[i]] >= 0.0) continue;
        const double room = state.x[i].y - p.floor;
        if (room < -step[n.y[i]] * to_floor) {
            to_floor = room / -step[n.y[i]];
            lands = i;
        }
    }
    return to_floor;
}

// One Newton step with a backtracking line search that keeps the energy falling; a particle that
// reaches the floor on the way sticks there (landed). Done when the free coordinates are balanced.
Step newton_step(const Problem& p, State& state, double& residual)
{
    const Numbering n = numbering(state);
    Eigen::VectorXd rhs;
    residual = free_force(state, n, gradient(p, state), rhs);
    if (n.count == 0 || residual <= 1e-7 * p.weight) return Step::done;
    // The exact Hessian while it is positive definite (quadratic convergence), else the safe one.
    Eigen::SimplicialLDLT<Sparse> solver(hessian(p, state, n, true));
    if (solver.info() != Eigen::Success || !(solver.vectorD().minCoeff() > 0.0))
        solver.compute(hessian(p, state, n, false));
    if (solver.info() != Eigen::Success) return Step::done;
    const Eigen::VectorXd step = solver.solve(rhs);
    std::size_t lands = 0;
    const double to_floor = fraction_to_floor(p, state, n, step, lands);
    double alpha =
        std::min({1.0, 0.05 * p.height / std::max(step.lpNorm<Eigen::Infinity>(), 1e-300), to_floor});
    if (alpha < to_floor) lands = state.x.size();
    const double e0 = energy(p, state, state.x);
    const double slope = -rhs.dot(step);
    for (int tries = 0; tries < 40; ++tries, alpha *= 0.5, lands = state.x.size()) {
        std::vector<Vec2> trial = state.x;
        for (std::size_t i = 0; i < trial.size(); ++i) {
            if (n.x[i] >= 0) trial[i].x += alpha * step[n.x[i]];
            if (n.y[i] >= 0) trial[i].y = std::max(p.floor, trial[i].y + alpha * step[n.y[i]]);
        }
        if (energy(p, state, trial) <= e0 + 1e-4 * alpha * slope) {
            state.x = std::move(trial);
            if (lands == state.x.size()) return Step::moved;
            state.x[lands].y = p.floor;
            state.contact[lands] = Contact::stuck;
            return Step::landed;
        }
    }
    return Step::done;
}

// Newton's iterations until the free coordinates balance; true when they do within the budget.
bool settle(const Problem& p, State& state, int& budget)
{
    while (budget-- > 0) {
        double residual = 0.0;
        if (newton_step(p, state, residual) == Step::done) return residual <= 1e-5 * p.weight;
    }
    return false;
}

// The stuck particle that friction holds with the most to spare (smallest |tangential| / normal):
// it never slides, so the body cannot drift along the floor. The floor's force on a particle on it
// balances g (the gradient without the floor), its tangential part less any sliding friction.
std::size_t anchor(const State& state, const std::vector<Vec2>& g)
{
    std::size_t best = state.x.size();
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        if (state.contact[i] != Contact::stuck || !(g[i].y > 0.0)) continue;
        const double ratio = std::abs(g[i].x) / g[i].y;
        if (ratio < lowest) {
            lowest = ratio;
            best = i;
        }
    }
    return best;
}

// The floor's reactions at equilibrium: a particle pulled up leaves the floor (the hardest pulled
// first); a stuck one whose tangential force passes mu N slides, unless it is the anchor; a sliding
// one whose springs' pull along the floor fell within mu N sticks where it is, else its friction
// becomes mu N of its present normal force. False when nothing changed enough to solve again.
bool update_contacts(const Problem& p, State& state)
{
    const std::vector<Vec2> g = gradient(p, state);
    const double small = 1e-9 * p.weight;
    std::size_t lifted = state.x.size();
    double hardest = small;
    for (std::size_t i = 0; i < state.x.size(); ++i)
        if (state.contact[i] != Contact::free && -g[i].y > hardest) {
            hardest = -g[i].y;
            lifted = i;
        }
    if (lifted < state.x.size()) {
        state.contact[lifted] = Contact::free;
        state.friction[lifted] = 0.0;
        return true;
    }
    const std::size_t held = anchor(state, g);
    bool changed = false;
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        const double normal = std::max(0.0, g[i].y);
        const double limit = p.friction * normal;
        const double pull = g[i].x + state.friction[i]; // along the floor, friction excluded
        if (state.contact[i] == Contact::stuck && i != held && std::abs(pull) > limit + small) {
            state.contact[i] = Contact::sliding;
            state.friction[i] = std::copysign(limit, pull);
            changed = true;
        } else if (state.contact[i] == Contact::sliding && std::abs(pull) <= limit) {
            state.contact[i] = Contact::stuck;
            state.friction[i] = 0.0;
            changed = true;
        } else if (state.contact[i] == Contact::sliding) {
            const double target = std::copysign(limit, pull);
            if (std::abs(target - state.friction[i]) > 1e-4 * limit + small) changed = true;
            state.friction[i] = target;
        }
    }
    return changed;
}

Vec2 centre_of_mass(const std::vector<Vec2>& x, const std::vector<double>& masses)
{
    Vec2 sum;
    double mass = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sum += x[i] * masses[i];
        mass += masses[i];
    }
    return sum / mass;
}

// 1 - height now / height of the rest shape turned by the best-fit rotation (about the centres of mass).
double sag_of(const Asset& asset, const std::vector<Vec2>& x, double floor)
{
    const Vec2 rest_centre = centre_of_mass(asset.positions, asset.masses);
    const Vec2 centre = centre_of_mass(x, asset.masses);
    double cos_part = 0.0, sin_part = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec2 r = asset.positions[i] - rest_centre;
        const Vec2 q = x[i] - centre;
        cos_part += asset.masses[i] * (r.x * q.x + r.y * q.y);
        sin_part += asset.masses[i] * (r.x * q.y - r.y * q.x);
    }
    const double angle = std::atan2(sin_part, cos_part);
    const double c = std::cos(angle), s = std::sin(angle);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, top = -lo;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec2 r = asset.positions[i] - rest_centre;
        const double y = s * r.x + c * r.y;
        lo = std::min(lo, y);
        hi = std::max(hi, y);
        top = std::max(top, x[i].y);
    }
    return 1.0 - (top - floor) / (hi - lo);
}

Problem problem_for(const Asset& asset, double scale)
{
    Problem p{asset, scale};
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (Vec2 q : asset.positions) {
        lo = std::min(lo, q.y);
        hi = std::max(hi, q.y);
    }
    p.floor = lo;
    p.height = hi - lo;
    for (double m : asset.masses) p.weight += m * standard_gravity;
    p.stretch_limit = (asset.features & feature::stretch_limit) != 0;
    return p;
}

// The body at rest, every particle within `band` of the floor stuck where it is.
State resting_on(const Asset& asset, const Problem& p, double band)
{
    State state{asset.positions, std::vector<Contact>(asset.positions.size(), Contact::free),
                std::vector<double>(asset.positions.size(), 0.0)};
    for (std::size_t i = 0; i < state.x.size(); ++i)
        if (state.x[i].y <= p.floor + band * p.height) state.contact[i] = Contact::stuck;
    return state;
}

// An equilibrium the body stays in: the exact Hessian over the free coordinates is positive
// definite (a saddle, where some part would buckle away, is not a rest).
bool stable(const Problem& p, const State& state)
{
    const Numbering n = numbering(state);
    if (n.count == 0) return true;
    const Eigen::SimplicialLDLT<Sparse> solver(hessian(p, state, n, true));
    return solver.info() == Eigen::Success && solver.vectorD().minCoeff() > 0.0;
}

// The sag at stiffness scale 1 of the body linearised at rest, stuck on its lowest hundredth: sag
// falls as 1 / scale in that model, which gives the nonlinear search its first guess.
double linear_sag(const Asset& asset)
{
    const Problem p = problem_for(asset, 1.0);
    State state = resting_on(asset, p, 0.01);
    const Numbering n = numbering(state);
    Eigen::VectorXd rhs;
    free_force(state, n, gradient(p, state), rhs);
    const Eigen::SimplicialLDLT<Sparse> solver(hessian(p, state, n, true));
    if (n.count == 0 || solver.info() != Eigen::Success) return 1.0;
    const Eigen::VectorXd step = solver.solve(rhs);
    // A small multiple of the linear response, measured, then scaled back: the linear model's sag.
    const double shrink = 1e-6;
    for (std::size_t i = 0; i < state.x.size(); ++i) {
        if (n.x[i] >= 0) state.x[i].x += shrink * step[n.x[i]];
        if (n.y[i] >= 0) state.x[i].y += shrink * step[n.y[i]];
    }
    const double sag = sag_of(asset, state.x, p.floor) / shrink;
    return sag > 0.0 && std::isfinite(sag) ? sag : 1.0;
}

// The pose a rigid copy of the body rolls to from the one it is drawn in: while its centre of mass
// is not above its lowest points, it turns about the outermost of them, towards the centre of mass,
// until another particle reaches the floor. Returns the angle (counter-clockwise, radians).
double rolled_angle(const Asset& asset)
{
    const Vec2 centre = centre_of_mass(asset.positions, asset.masses);
    const double pi = std::acos(-1.0);
    double angle = 0.0;
    for (std::size_t turn = 0; turn <= asset.positions.size(); ++turn) {
        const double c = std::cos(angle), s = std::sin(angle);
        std::vector<Vec2> q;
        double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
        for (Vec2 p : asset.positions) {
            const Vec2 r = p - centre;
            q.push_back({c * r.x - s * r.y, s * r.x + c * r.y});
            lowest = std::min(lowest, q.back().y);
            highest = std::max(highest, q.back().y);
        }
        const double tolerance = 1e-9 * (highest - lowest);
        double left = std::numeric_limits<double>::infinity(), right = -left;
        std::size_t left_pivot = 0, right_pivot = 0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            if (q[i].y > lowest + tolerance) continue;
            if (q[i].x < left) left = q[i].x, left_pivot = i;
            if (q[i].x > right) right = q[i].x, right_pivot = i;
        }
        if (left <= tolerance && right >= -tolerance) return angle;
        // Centre left of the support: turn counter-clockwise about its left end; right: clockwise.
        const bool ccw = left > tolerance;
        const Vec2 pivot = q[ccw ? left_pivot : right_pivot];
        double step = pi;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const Vec2 v = q[i] - pivot;
            if (length(v) <= tolerance) continue;
            const double a = std::clamp(std::atan2(v.y, v.x), 0.0, pi);
            step = std::min(step, ccw ? pi - a : a);
        }
        if (!(step > 0.0)) return angle;
        angle += ccw ? step : -step;
    }
    return angle;
}

// The asset turned to the pose it rests in (rolled_angle).
Asset rolled(const Asset& asset)
{
    Asset turned = asset;
    const double angle = rolled_angle(asset);
    const double c = std::cos(angle), s = std::sin(angle);
    for (Vec2& p : turned.positions) p = {c * p.x - s * p.y, s * p.x + c * p.y};
    return turned;
}

} // namespace

Sag floor_sag(const Asset& asset, double stiffness_scale)
{
    if (asset.positions.empty() || asset.springs.empty()) return {};
    const Problem p = problem_for(asset, stiffness_scale);
    if (!(p.height > 0.0)) return {};
    State state = resting_on(asset, p, 1e-9);
    int budget = max_newton_steps;
    bool settled = settle(p, state, budget);
    for (int round = 0; settled && round < max_contact_rounds && update_contacts(p, state); ++round)
        settled = settle(p, state, budget);
    settled = settled && stable(p, state);
    const double sag = sag_of(asset, state.x, p.floor);
    return {sag, settled && sag < 0.5};
}

Sag predicted_sag(const Asset& asset)
{
    return floor_sag(rolled(asset), 1.0);
}

// The stiffness scale at which a uniform column of the body's height and density would sag by
// `target`: rho g H / (2 E) (the calibrated springs give the lattice Young's modulus E).
double column_scale(const Asset& asset, double target)
{
    const Problem p = problem_for(asset, 1.0);
    double area = 0.0;
    for (const AssetTriangle& t : asset.triangles)
        area += std::abs(triangle_area(asset.positions[t.a], asset.positions[t.b], asset.positions[t.c]));
    return p.weight / std::max(area, 1e-300) * p.height / (2.0 * target);
}

// A safeguarded secant search on log(scale): sag goes as scale^-p (p = 1 for a linear body), and
// the bracket [soft, stiff] keeps it honest where the sag jumps (a part that buckles under its own
// weight below some stiffness). Where no scale gives the target, the stiff side of the jump wins:
// a body firmer than asked rather than one that folds. A mesh that rests at no stiffness tried
// (one with floppy modes folds at any) gets the column's scale.
double stiffness_scale_for_sag(const Asset& drawn, double target)
{
    const Asset asset = rolled(drawn);
    const double column = column_scale(asset, target);
    const double guess = linear_sag(asset) / target;
    double scale = std::isfinite(guess) && guess > 0.0 ? guess : column;
    double soft = 0.0, stiff = std::numeric_limits<double>::infinity();
    double last_scale = 0.0, last_sag = 0.0;
    int unrested = 0;
    for (int solve = 0; solve < max_searches && unrested < max_unrested; ++solve) {
        const Sag sag = floor_sag(asset, scale);
        const bool rests = sag.rests && sag.fraction > 0.0;
        if (rests && std::abs(sag.fraction / target - 1.0) < 0.01) return scale;
        unrested = rests ? 0 : unrested + 1;
        if (rests && sag.fraction < target)
            stiff = std::min(stiff, scale);
        else
            soft = std::max(soft, scale);
        if (std::isfinite(stiff) && stiff / soft < 1.002) return stiff;
        double next = scale * 4.0;
        if (rests) {
            double power = 1.0;
            if (last_scale > 0.0 && last_scale != scale)
                power =
                    std::clamp(std::log(last_sag / sag.fraction) / std::log(scale / last_scale), 0.25, 4.0);
            next = scale * std::pow(sag.fraction / target, 1.0 / power);
            last_scale = scale;
            last_sag = sag.fraction;
        }
        if (std::isfinite(stiff) && soft > 0.0 && !(next > soft && next < stiff))
            next = std::sqrt(soft * stiff);
        if (!std::isfinite(stiff) && next <= soft) next = soft * 4.0;
        scale = next;
    }
    return std::isfinite(stiff) ? stiff : column;
}

} // namespace meko::meshgen
