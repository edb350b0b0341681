#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "meko/error.hpp"
#include "meko/faults/kill_point.hpp"

int main(int argc, char** argv)
{
    try {
        meko::faults::kill_at_point_from_environment(); // for the fault tests: unset, nothing happens
    } catch (const meko::Error& e) {
        std::cerr << "meko: " << e.what() << '\n';
        return 2;
    }
    CLI::App app{"meko: bake 2D soft-body spring meshes from hulls, compare mesh algorithms, inspect "
                 "baked assets, simulate scenes headless and run the benchmarks.",
                 "meko"};
    app.set_version_flag("--version", "meko " MEKO_VERSION);
    app.require_subcommand(1);
    int exit_code = 0;
    meko::cli::add_bake_command(app, exit_code);
    meko::cli::add_compare_command(app, exit_code);
    meko::cli::add_inspect_command(app, exit_code);
    meko::cli::add_simulate_command(app, exit_code);
    meko::cli::add_bench_command(app, exit_code);
    meko::cli::add_import_command(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        std::cerr << "meko: " << e.what() << '\n';
        return 1;
    }
    return exit_code;
}
