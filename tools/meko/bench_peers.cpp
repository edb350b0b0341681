#include "bench_peers.hpp"

namespace meko::bench {

std::vector<PeerEngine> available_peers()
{
    std::vector<PeerEngine> peers;
    if (auto chipmunk = chipmunk_engine()) peers.push_back(*chipmunk);
    if (auto box2d = box2d_engine()) peers.push_back(*box2d);
    return peers;
}

} // namespace meko::bench
