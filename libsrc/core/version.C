#include "version.H"

namespace packFoam
{
std::string version() { return PACKFOAM_VERSION; }
std::string gitHash() { return PACKFOAM_GIT_HASH; }
} // namespace packFoam
