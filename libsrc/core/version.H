// packFoam version and git hash, for banners and provenance records.
#pragma once
#include <string>

namespace packFoam
{
std::string version();
std::string gitHash();
} // namespace packFoam
