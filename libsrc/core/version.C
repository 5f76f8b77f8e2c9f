#include "version.H"
#include "gitHash.H" // generated at build time: cmake/gitHash.cmake

namespace packFoam
{
std::string version() { return PACKFOAM_VERSION; }
std::string gitHash() { return PACKFOAM_GIT_HASH; }
} // namespace packFoam
