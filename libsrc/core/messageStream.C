#include "messageStream.H"

#include <atomic>
#include <fstream>

namespace packFoam
{

namespace
{
std::atomic<int> warnings{0};
bool quiet = false;
std::ofstream nullStream;
} // namespace

std::ostream& Info()
{
    if (quiet)
    {
        nullStream.setstate(std::ios::badbit);
        return nullStream;
    }
    return std::cout;
}

void warning(const std::string& message)
{
    ++warnings;
    std::cerr << "\n--> packFoam Warning :\n    " ;
    for (char c : message)
    {
        std::cerr << c;
        if (c == '\n') std::cerr << "    ";
    }
    std::cerr << "\n" << std::endl;
}

int warningCount() { return warnings; }

void setInfoQuiet(bool q) { quiet = q; }

} // namespace packFoam
