// meko-bench-peers: the peers benchmark's drop problem on the peer engines Debian packages
// (Chipmunk2D 7, Box2D 2.4), in an executable of its own so that neither `meko` nor `meko-bench`
// links a peer library.
//
//   meko-bench-peers --list                  the engines built in, one per line: "NAME VERSION"
//   meko-bench-peers ENGINE PROBLEM RUN      simulates the problem file on ENGINE, writes the run
//
// `meko bench --only peers` writes the problem file, runs this and reads the run file back; both
// formats are described in bench/suites/bench_peers_child.hpp. Errors are one line on stderr, exit 1.
#include <exception>
#include <iostream>
#include <optional>
#include <string_view>
#include <vector>

#include "bench_peers_child.hpp"
#include "meko/error.hpp"
#include "peer_engines.hpp"

namespace {

std::vector<meko::bench::PeerEngine> built_in()
{
    std::vector<meko::bench::PeerEngine> engines;
    for (auto engine : {meko::bench::chipmunk_engine(), meko::bench::box2d_engine()})
        if (engine) engines.push_back(*engine);
    return engines;
}

int run(std::string_view name, const char* problem, const char* run_file)
{
    for (const meko::bench::PeerEngine& engine : built_in()) {
        if (engine.name != name) continue;
        meko::bench::write_drop_run(run_file, engine.run(meko::bench::read_drop_problem(problem)));
        return 0;
    }
    std::cerr << "meko-bench-peers: " << name << ": no such engine here (see --list)\n";
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        if (argc == 2 && std::string_view(argv[1]) == "--list") {
            for (const auto& engine : built_in()) std::cout << engine.name << ' ' << engine.version << '\n';
            return 0;
        }
        if (argc == 4) return run(argv[1], argv[2], argv[3]);
        std::cerr << "usage: meko-bench-peers ENGINE PROBLEM_FILE RUN_FILE | --list\n";
        return 2;
    } catch (const std::exception& error) {
        std::cerr << "meko-bench-peers: " << error.what() << '\n';
        return 1;
    }
}
