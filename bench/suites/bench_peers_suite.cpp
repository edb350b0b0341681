#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>

#include "bench_drop_problem.hpp"
#include "bench_meko.hpp"
#include "bench_peers.hpp"
#include "bench_suites.hpp"

namespace meko::bench {

namespace {

constexpr double frame_dt = 1.0 / 60.0;   // the game frame every engine must keep up with
constexpr double body_size = 1.0;         // m, bounding box of each body
constexpr const char* peer_hull = "star"; // sample hull used as every engine's body
constexpr auto peer_algorithm = meshgen::Algorithm::greedy;
constexpr auto meko_integrator = Integrator::symplectic_euler;

struct PeerPlan {
    std::vector<int> body_counts;
    double seconds = 3.0;
};

PeerPlan plan_for(Scale scale)
{
    switch (scale) {
    case Scale::smoke: return {{1, 2}, 0.25};
    case Scale::quick: return {{1, 10, 100}, 3.0};
    case Scale::full: return {{1, 3, 10, 30, 100, 300, 1000}, 3.0};
    }
    return {};
}

// meko first, at the common step and at the 60 Hz frame with its own sub-steps ("meko-60hz", as a
// game steps it), then the peers found; Box2D 2.4's soft joints are implicit, so it is also shown at
// the plain 60 Hz frame step ("box2d-60hz", right after it).
std::vector<PeerEngine> engines(const std::filesystem::path& bin)
{
    std::vector<PeerEngine> list;
    PeerEngine meko{"meko", MEKO_VERSION,
                    [](const DropProblem& p) { return run_meko_drop(p, meko_integrator); }};
    meko.sleeping = default_world_def().sleeping; // the drop runs a default world: sleeping on, one worker
    list.push_back(meko);
    PeerEngine meko_frames = meko;
    meko_frames.name = "meko-60hz";
    meko_frames.frame_step = true;
    meko_frames.run = [](const DropProblem& p) { return run_meko_frames(p, meko_integrator); };
    list.push_back(meko_frames);
    for (const PeerEngine& peer : available_peers(bin)) {
        list.push_back(peer);
        if (peer.name != "box2d") continue;
        PeerEngine at_frame = peer;
        at_frame.name = "box2d-60hz";
        at_frame.frame_step = true;
        list.push_back(at_frame);
    }
    return list;
}

nlohmann::json measure(const PeerEngine& engine, const DropProblem& problem, Scale scale)
{
    DropProblem own = problem;
    if (engine.frame_step) {
        own.steps = static_cast<int>(std::lround(problem.steps * problem.step_dt / frame_dt));
        own.step_dt = frame_dt;
    }
    DropRun run = engine.run(own);
    // Short runs are repeated and the fastest kept; the verdict comes from the first run.
    if (scale != Scale::smoke && run.wall_seconds < 0.3) {
        for (int k = 0; k < 4; ++k)
            run.wall_seconds = std::min(run.wall_seconds, engine.run(own).wall_seconds);
    }
    const DropVerdict verdict = judge_drop_run(own, run);
    const double simulated = own.steps * own.step_dt;
    return {
        {"engine", engine.name},
        {"version", engine.version},
        {"bodies", own.body_origins.size()},
        {"particles", own.body_origins.size() * own.body.positions.size()},
        {"springs", own.body_origins.size() * own.body.springs.size()},
        {"step_dt", own.step_dt},
        {"steps", own.steps},
        {"engine_substeps", run.substeps > 0 ? run.substeps : engine.substeps},
        {"sleeping", engine.sleeping},
        {"simulated_s", simulated},
        {"wall_s", run.wall_seconds},
        {"wall_per_simulated_s", run.wall_seconds / simulated},
        {"tunneled_particles", verdict.tunneled_particles},
        {"tunneled", verdict.tunneled_particles > 0},
        {"blew_up", verdict.blew_up},
        {"body_contacts", run.body_contacts},
        {"obstacle_contacts", run.obstacle_contacts},
    };
}

double record_time(const nlohmann::json& records, const std::string& engine, std::size_t bodies)
{
    for (const auto& r : records) {
        if (r["engine"] == engine && r["bodies"] == bodies) return r["wall_per_simulated_s"].get<double>();
    }
    return 0.0;
}

} // namespace

SuiteResult run_peers_suite(const SuiteContext& context)
{
    const PeerPlan plan = plan_for(context.scale);
    const Asset body =
        scaled_to_size(bake_sample(sample_hull(context.samples, peer_hull), peer_algorithm), body_size);
    const double stable = predicted_stable_dt(body);
    // One common step for every engine: the frame split into the substeps meko needs (half the
    // predicted stable step, a margin for damping and contact).
    const int substeps = std::max(1, static_cast<int>(std::ceil(frame_dt / (0.5 * stable))));
    const double step_dt = frame_dt / substeps;

    nlohmann::json records = nlohmann::json::array();
    const std::vector<PeerEngine> list = engines(context.bin);
    for (const int bodies : plan.body_counts) {
        DropProblem problem = make_drop_problem(body, bodies, plan.seconds, step_dt);
        problem.body_contact = true;
        for (const PeerEngine& engine : list) {
            std::cerr << "[bench] peers: " << engine.name << ", " << bodies << " bodies\n";
            records.push_back(measure(engine, problem, context.scale));
        }
    }

    nlohmann::json parameters = {
        {"hull", peer_hull},
        {"algorithm", meshgen::to_string(peer_algorithm)},
        {"body_particles", body.positions.size()},
        {"body_springs", body.springs.size()},
        {"body_size_m", body_size},
        {"meko_integrator", to_string(meko_integrator)},
        {"frame_dt", frame_dt},
        {"substeps", substeps},
        {"step_dt", step_dt},
        {"predicted_stable_dt", stable},
        {"seconds", plan.seconds},
        // Bodies collide with each other in every engine (meko's body contact; circles of different
        // bodies in the peers), never with themselves.
        {"body_contact", true},
        {"particle_radius_m", make_drop_problem(body, 1, plan.seconds, step_dt).particle_radius},
        {"peers", nlohmann::json::array()},
    };
    for (const PeerEngine& engine : list) parameters["peers"].push_back(engine.name);

    SuiteResult result{result_document("peers", context.scale, parameters, records), {}};
    const std::size_t largest = static_cast<std::size_t>(plan.body_counts.back());
    const double meko_time = record_time(records, "meko", largest);
    const double meko_frame_time = record_time(records, "meko-60hz", largest);
    for (const PeerEngine& engine : list) {
        const double t = record_time(records, engine.name, largest);
        std::string value = format_number(t, 3) + " s per simulated s";
        const bool peer = engine.name.rfind("meko", 0) != 0;
        std::string over; // the peer's time over meko's, and over meko-60hz's for a 60 Hz peer
        if (peer && meko_time > 0.0) over = format_number(t / meko_time, 3) + "x meko";
        if (peer && engine.frame_step && meko_frame_time > 0.0)
            over += (over.empty() ? "" : ", ") + format_number(t / meko_frame_time, 3) + "x meko-60hz";
        if (!over.empty()) value += " (" + over + ")";
        for (const auto& r : records) {
            if (r["engine"] == engine.name && r["bodies"] == largest) {
                if (r["tunneled"].get<bool>()) value += ", tunneled";
                if (r["blew_up"].get<bool>()) value += ", blew up";
            }
        }
        result.summary.push_back({"peers", engine.name + ", " + std::to_string(largest) + " bodies", value});
    }
    return result;
}

} // namespace meko::bench
