#include "error.H"

#include <algorithm>
#include <sstream>
#include <vector>

namespace packFoam
{

FatalError::FatalError(const std::string& message)
: std::runtime_error("\n--> packFoam FATAL ERROR:\n" + message + "\n"), message_(message)
{}

std::string FatalIOError::format(const std::string& message, const std::string& file,
                                 int line, const std::string& keyword)
{
    std::ostringstream os;
    os << "\n--> packFoam FATAL IO ERROR:\n";
    if (!keyword.empty()) os << "keyword " << keyword << ": ";
    os << message << "\n\nfile: " << (file.empty() ? "<unknown>" : file);
    if (line > 0) os << " at line " << line;
    os << ".\n";
    return os.str();
}

FatalIOError::FatalIOError(const std::string& message, const std::string& file, int line,
                           const std::string& keyword)
: FatalError(message), file_(file), line_(line), keyword_(keyword)
{
    // runtime_error's what() is fixed at construction; rebuild it with location.
    static_cast<std::runtime_error&>(*this) =
        std::runtime_error(format(message, file, line, keyword));
}

int editDistance(const std::string& a, const std::string& b)
{
    std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = int(j);
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        cur[0] = int(i);
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const int subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

} // namespace packFoam
