// meko inspect: a baked asset's contents and quality metrics, as text or JSON.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "meko/asset.hpp"
#include "meko/world.hpp"
#include "metric_rows.hpp"
#include "report.hpp"
#include "table.hpp"

namespace meko::cli {
namespace {

struct InspectSettings {
    std::string input;
    bool json = false;
};

// Ranges of one spring kind's values.
struct KindSummary {
    std::size_t count = 0;
    double stiffness[2] = {INFINITY, -INFINITY};
    double damping[2] = {INFINITY, -INFINITY};
    double rest_length[2] = {INFINITY, -INFINITY};
};

void widen(double range[2], double value)
{
    range[0] = std::min(range[0], value);
    range[1] = std::max(range[1], value);
}

std::vector<KindSummary> summarise_springs(const Asset& asset)
{
    std::vector<KindSummary> kinds(spring_kind_count);
    for (const AssetSpring& s : asset.springs) {
        KindSummary& k = kinds[static_cast<std::size_t>(s.kind)];
        ++k.count;
        widen(k.stiffness, s.stiffness);
        widen(k.damping, s.damping);
        widen(k.rest_length, s.rest_length);
    }
    return kinds;
}

double total_mass(const Asset& asset)
{
    double total = 0.0;
    for (double m : asset.masses) total += m;
    return total;
}

std::string hex(std::uint64_t value)
{
    char text[19];
    std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(value));
    return text;
}

// "plain springs", or the body model's non-zero parts: "pressure 400 N/m, shape matching 0.5".
std::string model_text(const BodyModel& m)
{
    std::string text;
    if (m.pressure > 0.0) text = "pressure " + format_number(m.pressure) + " N/m";
    if (m.shape_stiffness > 0.0) {
        if (!text.empty()) text += ", ";
        text += "shape matching " + format_number(m.shape_stiffness);
        if (m.shape_linear > 0.0) text += " (linear " + format_number(m.shape_linear) + ")";
    }
    return text.empty() ? "plain springs" : text;
}

std::string features_text(std::uint32_t features)
{
    return (features & feature::stretch_limit) != 0 ? "stretch_limit" : "none";
}

std::string range_text(const double range[2])
{
    return format_number(range[0]) + " .. " + format_number(range[1]);
}

// The body's largest stable step with `integrator`, as the runtime computes it for a World (scale 1).
double stable_step_with(const Asset& asset, Integrator integrator)
{
    WorldDef def;
    def.integrator = integrator;
    World world(def);
    return world.stable_step(world.add_body(asset));
}

std::string step_text(double seconds)
{
    return std::isfinite(seconds) ? format_number(seconds * 1e3) + " ms" : "any step";
}

void print_stable_steps(const Asset& asset)
{
    Table steps;
    steps.add_row({"integrator", "largest stable step"});
    for (const Integrator integrator : all_integrators())
        steps.add_row({to_string(integrator), step_text(stable_step_with(asset, integrator))});
    steps.print(std::cout);
}

void print_text(const Asset& asset)
{
    std::cout << "name:        " << asset.name << '\n'
              << "generator:   " << asset.generator << '\n'
              << "parameters:  " << asset.parameters << '\n'
              << "source hash: " << hex(asset.source_hash) << '\n'
              << "features:    " << features_text(asset.features) << '\n'
              << "model:       " << model_text(asset.model) << '\n'
              << "particles:   " << asset.positions.size() << " (hull loop " << asset.hull.size()
              << "), total mass " << format_number(total_mass(asset)) << " kg\n"
              << "springs:     " << asset.springs.size() << '\n'
              << "triangles:   " << asset.triangles.size() << "\n\n";
    Table springs;
    springs.add_row({"spring kind", "count", "stiffness (N/m)", "damping (N*s/m)", "rest length"});
    const auto kinds = summarise_springs(asset);
    for (int k = 0; k < spring_kind_count; ++k) {
        const KindSummary& s = kinds[static_cast<std::size_t>(k)];
        if (s.count == 0) {
            springs.add_row({to_string(static_cast<SpringKind>(k)), "0"});
            continue;
        }
        springs.add_row({to_string(static_cast<SpringKind>(k)), std::to_string(s.count),
                         range_text(s.stiffness), range_text(s.damping), range_text(s.rest_length)});
    }
    springs.print(std::cout);
    std::cout << '\n';
    Table metrics;
    metrics.add_row({"metric", "value"});
    for (const MetricRow& row : metric_rows()) metrics.add_row({row.label, row.value(asset.metrics)});
    metrics.print(std::cout);
    std::cout << '\n';
    print_stable_steps(asset);
    std::cout << "\nsag at rest: " << meshgen::sag_text(meshgen::predicted_sag(asset))
              << " of its height, on a floor under standard gravity\n";
}

// The metrics object exactly as the asset's .meko.json form writes it (one mapping, in the runtime).
nlohmann::json metrics_json(const Asset& asset)
{
    return nlohmann::json::parse(encode_asset_json(asset)).at("metrics");
}

// Seconds per integrator; null for the ones stable at any step.
nlohmann::json stable_steps_json(const Asset& asset)
{
    nlohmann::json steps = nlohmann::json::object();
    for (const Integrator integrator : all_integrators()) {
        const double h = stable_step_with(asset, integrator);
        steps[to_string(integrator)] = std::isfinite(h) ? nlohmann::json(h) : nlohmann::json();
    }
    return steps;
}

void print_json(const Asset& asset)
{
    nlohmann::json springs = nlohmann::json::object();
    const auto kinds = summarise_springs(asset);
    for (int k = 0; k < spring_kind_count; ++k) {
        const KindSummary& s = kinds[static_cast<std::size_t>(k)];
        nlohmann::json entry = {{"count", s.count}};
        if (s.count > 0) {
            entry["stiffness"] = {s.stiffness[0], s.stiffness[1]};
            entry["damping"] = {s.damping[0], s.damping[1]};
            entry["rest_length"] = {s.rest_length[0], s.rest_length[1]};
        }
        springs[to_string(static_cast<SpringKind>(k))] = entry;
    }
    const nlohmann::json out = {{"name", asset.name},
                                {"generator", asset.generator},
                                {"parameters", nlohmann::json::parse(asset.parameters)},
                                {"source_hash", hex(asset.source_hash)},
                                {"features", features_text(asset.features)},
                                {"model",
                                 {{"pressure", asset.model.pressure},
                                  {"shape_stiffness", asset.model.shape_stiffness},
                                  {"shape_linear", asset.model.shape_linear}}},
                                {"particles", asset.positions.size()},
                                {"hull_loop", asset.hull.size()},
                                {"total_mass", total_mass(asset)},
                                {"springs", springs},
                                {"triangles", asset.triangles.size()},
                                {"metrics", metrics_json(asset)},
                                {"stable_steps", stable_steps_json(asset)},
                                {"sag", sag_json(meshgen::predicted_sag(asset))}};
    std::cout << out.dump(2) << '\n';
}

} // namespace

void add_inspect_command(CLI::App& app, int& exit_code)
{
    auto settings = std::make_shared<InspectSettings>();
    auto* sub = app.add_subcommand("inspect", "Print a baked asset's contents and quality metrics");
    sub->add_option("asset", settings->input, "a .meko or .meko.json file")->required();
    sub->add_flag("--json", settings->json, "print JSON instead of text");
    sub->callback([settings, &exit_code] {
        // A malformed asset throws meko::Error; main() prints the loader's message and fails.
        const Asset asset = read_asset(settings->input);
        if (settings->json)
            print_json(asset);
        else
            print_text(asset);
        exit_code = 0;
    });
}

} // namespace meko::cli
