// meko import: a hull source (.hull.json) from a sprite (PNG, JPEG, ...) or an SVG file.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "meko/asset.hpp"
#include "meko/error.hpp"
#include "meko/import/import.hpp"
#include "meko/internal/file_io.hpp"

namespace meko::cli {
namespace {

namespace fs = std::filesystem;

struct ImportSettings {
    std::string input;
    std::string output; // empty: <name>.hull.json in the current folder
    import::ImportOptions options;
    bool verbose = false;
    bool no_texture = false;
};

constexpr std::string_view hull_suffix = ".hull.json";

// OUT.hull.json for one hull; OUT-1.hull.json, OUT-2.hull.json, ... for several.
fs::path output_path(const std::string& output, const std::string& name, std::size_t index, std::size_t count)
{
    std::string base = output.empty() ? name : output;
    if (base.ends_with(hull_suffix)) base.resize(base.size() - hull_suffix.size());
    if (count > 1 && !output.empty()) base += "-" + std::to_string(index + 1);
    return base + std::string(hull_suffix);
}

void print_summary(const ImportSettings& settings, const import::Imported& imported,
                   const std::vector<fs::path>& written)
{
    std::size_t vertices = 0;
    for (const auto& hull : imported.hulls) vertices += hull.hull.size();
    std::cout << "meko import: " << settings.input << ": " << imported.hulls.size() << " hull(s), "
              << vertices << " vertices, scale " << imported.scale << " m per " << imported.unit
              << (settings.options.scale > 0.0 ? "" : " (chosen: 1 m across)") << " ->";
    for (const fs::path& path : written) std::cout << ' ' << path.string();
    std::cout << '\n';
}

// The pixels traced, the tolerance and the scale, with every digit, so that another renderer can draw the
// same pixels (bench/real_art.py does).
void print_grid(const ImportSettings& settings, const import::Imported& imported)
{
    const import::Grid& g = imported.grid;
    std::ostringstream line;
    line << std::setprecision(17) << "meko import: " << settings.input << ": traced " << g.columns << " x "
         << g.rows << " pixels of " << g.pixel << " " << imported.unit << " from (" << g.x << ", " << g.y
         << "), tolerance " << imported.tolerance << " " << imported.unit << ", scale " << imported.scale
         << " m per " << imported.unit << "\n";
    std::cerr << line.str();
}

void run_import(const ImportSettings& settings)
{
    import::Imported imported = import::import_file(settings.input, settings.options);
    if (settings.verbose) print_grid(settings, imported);
    if (imported.holes_dropped > 0)
        std::cerr << "meko import: warning: " << settings.input << ": " << imported.holes_dropped
                  << " hole(s) dropped (hulls have none)\n";
    for (const std::string& warning : imported.warnings)
        std::cerr << "meko import: warning: " << settings.input << ": " << warning << "\n";
    // Every hull is made and validated before any file is written.
    std::vector<fs::path> paths;
    for (std::size_t i = 0; i < imported.hulls.size(); ++i)
        paths.push_back(output_path(settings.output, imported.hulls[i].name, i, imported.hulls.size()));
    for (const fs::path& path : paths)
        if (path.has_parent_path()) fs::create_directories(path.parent_path());
    // The pictures first: a hull file never points at a picture that is not there.
    import::attach_pictures(imported, settings.input, paths);
    for (std::size_t i = 0; i < paths.size(); ++i)
        write_file_atomically(paths[i], meshgen::encode_hull_json(imported.hulls[i]));
    print_summary(settings, imported, paths);
}

} // namespace

void add_import_command(CLI::App& app, int& exit_code)
{
    auto settings = std::make_shared<ImportSettings>();
    auto* sub = app.add_subcommand(
        "import", "Make a .hull.json from a sprite (PNG, JPEG, BMP, TGA, GIF) or an SVG file");
    sub->add_option("input", settings->input, "image or SVG file")->required();
    sub->add_option("-o,--output", settings->output,
                    "output .hull.json (default <name>.hull.json here; with --all OUT-1.hull.json, ...)");
    auto& t = settings->options.trace;
    sub->add_option(
           "--threshold", t.threshold,
           "a pixel is inside when its alpha (or darkness; for SVG, the rendering's alpha) is at least this")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    sub->add_option("--tolerance", t.tolerance,
                    "the hull stays this close to the traced outline, in pixels or SVG units; 0 = 1/500 of "
                    "the picture's longer side (for a raster image at most 1 pixel)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    sub->add_option("--smoothness", t.smoothness, "potrace corner threshold, 0 = sharp corners, 1.33 = round")
        ->check(CLI::Range(0.0, 1.3334))
        ->capture_default_str();
    sub->add_option("--scale", settings->options.scale,
                    "metres per pixel or SVG unit (default: the shape is 1 m across)")
        ->check(CLI::PositiveNumber);
    sub->add_option("--name", settings->options.name,
                    "hull name (default: the input's file name up to its first dot)");
    sub->add_flag("--all", settings->options.all,
                  "one hull per shape (largest first) instead of the largest only");
    sub->add_flag("--no-texture", settings->no_texture,
                  "the outline only: record no picture (by default each hull's \"texture\" is the sprite "
                  "itself, or an SVG's rendering written beside the hull file as <hull name>.png)");
    sub->add_option("--texture-size", settings->options.texture_size,
                    "an SVG's picture: pixels along its longer side, " +
                        std::to_string(import::min_texture_size) + " to " +
                        std::to_string(import::max_texture_size))
        ->capture_default_str();
    sub->add_flag("--verbose", settings->verbose,
                  "also print the pixels traced (an SVG's rendering: size, pixel, top-left corner) and the "
                  "tolerance used, on stderr");
    sub->callback([settings, &exit_code] {
        settings->options.texture = !settings->no_texture;
        run_import(*settings);
        exit_code = 0;
    });
}

} // namespace meko::cli
