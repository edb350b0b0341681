// meko bake: hulls to baked assets, many inputs and algorithms, in parallel, with a report.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "bake_preview.hpp"
#include "commands.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "meko/world.hpp"
#include "mesh_flags.hpp"
#include "progress.hpp"
#include "report.hpp"
#include "table.hpp"

namespace meko::cli {
namespace {

namespace fs = std::filesystem;

struct BakeSettings {
    std::vector<std::string> inputs;
    std::vector<std::string> algorithms;
    std::string output_dir = ".";
    std::string format = "binary";
    unsigned jobs = 0;
    std::string report;
    MeshOverrides overrides;
    bool preview = false;           // also write <name>.<algorithm>.png, a picture of each mesh
    bool strict = false;            // a mesh with floppy modes fails its bake instead of warning
    bool record_build_time = false; // write metrics.build_ms into the assets (they then differ per bake)
};

// One hull to bake: where it came from and, when it could be read, its contents.
struct Input {
    std::string path;
    std::optional<meshgen::HullSource> hull;
    std::string error;
};

constexpr const char* hull_suffix = ".hull.json";

bool is_hull_file(const fs::path& path)
{
    const std::string name = path.filename().string();
    return name.size() > std::string_view(hull_suffix).size() && name.ends_with(hull_suffix);
}

// Files as given; directories contribute their *.hull.json files, sorted by name.
std::vector<Input> expand_inputs(const std::vector<std::string>& given)
{
    std::vector<Input> inputs;
    for (const std::string& path : given) {
        std::error_code ec;
        if (!fs::is_directory(path, ec)) {
            inputs.push_back({path, std::nullopt, ""});
            continue;
        }
        std::vector<std::string> found;
        for (const auto& entry : fs::directory_iterator(path, ec))
            if (entry.is_regular_file() && is_hull_file(entry.path())) found.push_back(entry.path().string());
        std::sort(found.begin(), found.end());
        if (found.empty())
            inputs.push_back({path, std::nullopt, path + ": directory holds no *.hull.json file"});
        for (std::string& f : found) inputs.push_back({std::move(f), std::nullopt, ""});
    }
    return inputs;
}

void read_inputs(std::vector<Input>& inputs, const MeshOverrides& overrides)
{
    std::map<std::string, std::string> owner_of_name;
    for (Input& input : inputs) {
        if (!input.error.empty()) continue;
        try {
            meshgen::HullSource hull = meshgen::read_hull_file(input.path);
            apply(overrides, hull);
            meshgen::validate_settings(hull.material, hull.options, input.path);
            const auto [it, fresh] = owner_of_name.emplace(hull.name, input.path);
            if (!fresh)
                throw Error(input.path, "name",
                            "\"" + hull.name + "\" is also the name of " + it->second +
                                ", their outputs would collide");
            input.hull = std::move(hull);
        } catch (const std::exception& e) {
            input.error = e.what();
        }
    }
}

std::vector<meshgen::Algorithm> chosen_algorithms(const std::vector<std::string>& names)
{
    if (names.empty()) return {meshgen::Algorithm::greedy};
    std::vector<meshgen::Algorithm> chosen;
    for (const std::string& name : names) {
        if (name == "all") {
            const auto all = meshgen::all_algorithms();
            return {all.begin(), all.end()};
        }
        const auto a = *meshgen::parse_algorithm(name);
        if (std::find(chosen.begin(), chosen.end(), a) == chosen.end()) chosen.push_back(a);
    }
    return chosen;
}

std::vector<AssetFormat> chosen_formats(const std::string& format)
{
    if (format == "json") return {AssetFormat::json};
    if (format == "both") return {AssetFormat::binary, AssetFormat::json};
    return {AssetFormat::binary};
}

// What a mesh with floppy modes means, for the warning (or, with --strict, the error) line.
std::string floppy_problem(const QualityMetrics& metrics)
{
    return std::to_string(metrics.floppy_modes) +
           " floppy mode(s): the body can fold without stretching a spring (greedy --greedy-finish cdt "
           "and the other algorithms give rigid meshes)";
}

struct Job {
    const Input* input = nullptr;
    meshgen::Algorithm algorithm{};
};

// Empty, or why a World at its default step cannot keep this body stable: its stable step needs
// more substeps than the world takes (a stiff material on a weak mesh, e.g. slivers).
std::string substeps_problem(const QualityMetrics& metrics)
{
    const double dt = WorldDef{}.dt;
    if (!(metrics.stable_dt > 0.0) || dt / metrics.stable_dt <= World::max_auto_substeps) return {};
    return "its stable step (" + format_number(metrics.stable_dt * 1e6, 3) + " us) needs more than " +
           std::to_string(World::max_auto_substeps) + " substeps of a " + format_number(1.0 / dt, 3) +
           " Hz step: the mesh is weak for its material (min triangle angle " +
           format_number(metrics.min_triangle_angle_deg, 2) + " deg); try -a refined";
}

// Empty, or how a preset body sags when its mesh could not carry the preset's stiffness within
// meshgen::preset_substep_budget substeps (or no stiffness made it rest).
std::string preset_problem(const meshgen::Material& material, const meshgen::Sag& sag,
                           const QualityMetrics& metrics)
{
    const double target = material.sag > 0.0 ? material.sag : meshgen::preset_sag(material.preset);
    if (sag.rests && std::abs(sag.fraction - target) <= 0.2 * target) return {};
    const std::string instead =
        sag.rests ? "sags " + meshgen::sag_text(sag) + " at rest instead of the preset's "
                  : "cannot rest (its springs do not hold it) instead of sagging the preset's ";
    return instead + format_number(100.0 * target, 3) + "%: the mesh cannot carry that stiffness within " +
           std::to_string(meshgen::preset_substep_budget) + " substeps (min triangle angle " +
           format_number(metrics.min_triangle_angle_deg, 2) + " deg); try -a refined";
}

BakeResult run_job(const Job& job, const BakeSettings& settings)
{
    BakeResult result;
    result.input = job.input->path;
    result.algorithm = meshgen::to_string(job.algorithm);
    try {
        const meshgen::HullSource& hull = *job.input->hull;
        Asset asset = meshgen::bake(hull, job.algorithm);
        // A wall-clock time is the only part of an asset that differs between two bakes of one hull;
        // the report keeps it.
        const double build_ms = asset.metrics.build_ms;
        if (!settings.record_build_time) asset.metrics.build_ms = 0.0;
        if (settings.strict && asset.metrics.floppy_modes > 0)
            throw Error("", "--strict", floppy_problem(asset.metrics));
        for (AssetFormat format : chosen_formats(settings.format)) {
            const fs::path out = fs::path(settings.output_dir) /
                                 (hull.name + "." + result.algorithm + asset_extension(format));
            // The picture first: an asset never points at a picture that is not there.
            meshgen::place_texture(asset, fs::path(job.input->path).parent_path(), out);
            write_asset(asset, out, format);
            result.outputs.push_back(out.string());
        }
        if (settings.preview) {
            const fs::path png =
                fs::path(settings.output_dir) / (hull.name + "." + result.algorithm + ".png");
            write_mesh_preview(asset, png);
            result.outputs.push_back(png.string());
        }
        result.metrics = asset.metrics;
        result.metrics.build_ms = build_ms;
        const bool preset = hull.material.mode == meshgen::CoefficientMode::preset;
        if (preset || !settings.report.empty()) result.sag = meshgen::predicted_sag(asset);
        // A floppy mesh folds whatever its stiffness; its own warning says so.
        if (preset && asset.metrics.floppy_modes == 0)
            result.sag_warning = preset_problem(hull.material, result.sag, asset.metrics);
        result.ok = true;
    } catch (const std::exception& e) {
        result.error = e.what();
    }
    return result;
}

// Runs every job on `threads` workers; results keep the jobs' order.
std::vector<BakeResult> run_jobs(const std::vector<Job>& jobs, const BakeSettings& settings, unsigned threads)
{
    std::vector<BakeResult> results(jobs.size());
    Progress progress(jobs.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t k = next++; k < jobs.size(); k = next++) {
            results[k] = run_job(jobs[k], settings);
            progress.step(results[k].input + " " + results[k].algorithm);
        }
    };
    std::vector<std::jthread> workers;
    for (unsigned t = 1; t < threads; ++t) workers.emplace_back(work);
    work();
    return results;
}

unsigned thread_count(unsigned requested, std::size_t jobs)
{
    const unsigned wanted = requested > 0 ? requested : std::max(1u, std::thread::hardware_concurrency());
    return static_cast<unsigned>(std::clamp<std::size_t>(jobs, 1, wanted));
}

void prepare_output_dir(const std::string& dir)
{
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir)) throw Error(dir, "-o", "is not a directory and cannot be created");
}

int bake(const BakeSettings& settings)
{
    if (!settings.report.empty() && !is_report_path(settings.report))
        throw Error(settings.report, "--report", "extension must be .json, .csv or .md");
    prepare_output_dir(settings.output_dir);
    std::vector<Input> inputs = expand_inputs(settings.inputs);
    read_inputs(inputs, settings.overrides);
    const std::vector<meshgen::Algorithm> algorithms = chosen_algorithms(settings.algorithms);

    std::vector<Job> jobs;
    for (const Input& input : inputs)
        if (input.hull)
            for (meshgen::Algorithm a : algorithms) jobs.push_back({&input, a});
    const std::vector<BakeResult> baked = run_jobs(jobs, settings, thread_count(settings.jobs, jobs.size()));

    std::vector<BakeResult> report;
    std::size_t next_baked = 0;
    std::size_t failed_inputs = 0;
    std::size_t written = 0;
    for (const Input& input : inputs) {
        bool failed = !input.hull;
        if (failed) std::cerr << input.error << '\n';
        for (meshgen::Algorithm a : algorithms) {
            if (!input.hull) {
                report.push_back({input.path, meshgen::to_string(a), false, input.error, {}, {}, {}, {}});
                continue;
            }
            const BakeResult& r = baked[next_baked++];
            if (!r.ok) std::cerr << r.input << " (" << r.algorithm << "): " << r.error << '\n';
            if (r.ok && r.metrics.floppy_modes > 0)
                std::cerr << r.input << " (" << r.algorithm << "): warning: " << floppy_problem(r.metrics)
                          << '\n';
            if (r.ok && !r.sag_warning.empty())
                std::cerr << r.input << " (" << r.algorithm << "): warning: " << r.sag_warning << '\n';
            if (r.ok && !substeps_problem(r.metrics).empty())
                std::cerr << r.input << " (" << r.algorithm << "): warning: " << substeps_problem(r.metrics)
                          << '\n';
            failed = failed || !r.ok;
            written += r.outputs.size();
            report.push_back(r);
        }
        if (failed) ++failed_inputs;
    }
    if (!settings.report.empty()) write_report(settings.report, report);
    std::cout << "meko bake: " << inputs.size() << " input(s), " << algorithms.size() << " algorithm(s), "
              << written << " file(s) written to " << settings.output_dir << ", " << failed_inputs
              << " input(s) failed\n";
    return failed_inputs == 0 ? 0 : 1;
}

std::vector<std::string> algorithm_names()
{
    std::vector<std::string> names{"all"};
    for (meshgen::Algorithm a : meshgen::all_algorithms()) names.emplace_back(meshgen::to_string(a));
    return names;
}

} // namespace

void add_bake_command(CLI::App& app, int& exit_code)
{
    auto settings = std::make_shared<BakeSettings>();
    auto* sub =
        app.add_subcommand("bake", "Bake .hull.json files (or directories of them) into .meko assets");
    sub->add_option("inputs", settings->inputs, "hull files or directories of *.hull.json")->required();
    sub->add_option("-a,--algorithm", settings->algorithms,
                    "mesh algorithm, repeatable; \"all\" for every one "
                    "(default greedy)")
        ->check(CLI::IsMember(algorithm_names()));
    sub->add_option("-o,--output", settings->output_dir, "output directory (created if missing)");
    sub->add_option("--format", settings->format, "asset form")
        ->check(CLI::IsMember({"binary", "json", "both"}));
    sub->add_option("-j,--jobs", settings->jobs, "worker threads, 0 = one per core");
    sub->add_option("--report", settings->report, "write a report: FILE.json, FILE.csv or FILE.md");
    add_mesh_flags(*sub, settings->overrides);
    sub->add_flag("--strict", settings->strict,
                  "a mesh with floppy modes is an error (not written) instead of a warning");
    sub->add_flag("--record-build-time", settings->record_build_time,
                  "write the mesh algorithm's time into each asset (metrics.build_ms); without it the "
                  "field is 0, so that two bakes of a hull give the same bytes");
    sub->add_flag("--preview", settings->preview,
                  "also write <name>.<algorithm>.png: the mesh's fill triangles and springs by kind");
    sub->callback([settings, &exit_code] { exit_code = bake(*settings); });
}

} // namespace meko::cli
