// meko compare: one hull, every algorithm, metrics side by side.

#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.hpp"
#include "meko/meshgen/meshgen.hpp"
#include "mesh_flags.hpp"
#include "metric_rows.hpp"
#include "table.hpp"

namespace meko::cli {
namespace {

struct CompareSettings {
    std::string input;
    MeshOverrides overrides;
};

int compare(const CompareSettings& settings)
{
    meshgen::HullSource hull = meshgen::read_hull_file(settings.input);
    apply(settings.overrides, hull);
    meshgen::validate_settings(hull.material, hull.options, settings.input);

    std::vector<std::string> header{"metric"};
    std::vector<QualityMetrics> metrics;
    std::vector<std::string> errors;
    for (meshgen::Algorithm a : meshgen::all_algorithms()) {
        header.emplace_back(meshgen::to_string(a));
        try {
            metrics.push_back(meshgen::bake(hull, a).metrics);
            errors.emplace_back();
        } catch (const std::exception& e) {
            metrics.emplace_back();
            errors.emplace_back(e.what());
        }
    }
    Table table;
    table.add_row(header);
    for (const MetricRow& row : metric_rows()) {
        std::vector<std::string> cells{row.label};
        for (std::size_t k = 0; k < metrics.size(); ++k)
            cells.push_back(errors[k].empty() ? row.value(metrics[k]) : "failed");
        table.add_row(std::move(cells));
    }
    std::cout << hull.name << " (" << settings.input << ")\n";
    table.print(std::cout);
    int code = 0;
    for (std::size_t k = 0; k < errors.size(); ++k) {
        if (errors[k].empty()) continue;
        std::cerr << settings.input << " (" << header[k + 1] << "): " << errors[k] << '\n';
        code = 1;
    }
    return code;
}

} // namespace

void add_compare_command(CLI::App& app, int& exit_code)
{
    auto settings = std::make_shared<CompareSettings>();
    auto* sub = app.add_subcommand("compare",
                                   "Mesh one hull with every algorithm and print the metrics side by side");
    sub->add_option("hull", settings->input, "a .hull.json file")->required();
    add_mesh_flags(*sub, settings->overrides);
    sub->callback([settings, &exit_code] { exit_code = compare(*settings); });
}

} // namespace meko::cli
