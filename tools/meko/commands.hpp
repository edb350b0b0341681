#pragma once

// Each subcommand of the meko CLI lives in its own file and registers itself here.
// A subcommand's callback stores its exit code in `exit_code`; errors are thrown as exceptions
// and reported by main() as one line on stderr.

namespace CLI {
class App;
}

namespace meko::cli {

void add_bake_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_inspect_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_import_command(CLI::App& app, int& exit_code);

} // namespace meko::cli
