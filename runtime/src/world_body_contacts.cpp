#include "meko/world.hpp"

namespace meko {

void World::resolve_body_contacts()
{
    mLastBodyContacts = 0;
}

} // namespace meko
