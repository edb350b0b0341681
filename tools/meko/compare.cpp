#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"

namespace meko::cli {

void add_compare_command(CLI::App& app, int& exit_code)
{
    auto* sub = app.add_subcommand("compare", "(not built yet)");
    sub->callback([&exit_code] {
        std::cerr << "meko compare: not built yet\n";
        exit_code = 2;
    });
}

} // namespace meko::cli
