// Info and Warning streams. Info goes to stdout; warnings to stderr with a
// "--> packFoam Warning" banner, counted so tests and the end-of-run summary can read them.
#pragma once

#include <iostream>
#include <string>

namespace packFoam
{

std::ostream& Info();

// Print a warning (message may span lines) and count it.
void warning(const std::string& message);

// Number of warnings printed so far by this process.
int warningCount();

// Silence Info (used by -dry-run checks in tests and by utilities writing to stdout).
void setInfoQuiet(bool quiet);

} // namespace packFoam
