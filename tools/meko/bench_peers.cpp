#include "bench_peers.hpp"

namespace meko::bench {

std::vector<PeerEngine> available_peers(const std::filesystem::path& bin)
{
    std::vector<PeerEngine> peers;
    if (auto chipmunk = chipmunk_engine()) peers.push_back(*chipmunk);
    if (auto box2d = box2d_engine()) peers.push_back(*box2d);
    if (auto box2d_v3 = box2d_v3_engine(bin)) peers.push_back(*box2d_v3);
    return peers;
}

} // namespace meko::bench
