#include "postFitData.H"
#include "error.H"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <sys/stat.h>

namespace packFoam
{

std::vector<std::string> splitWords(const std::string& text)
{
    std::vector<std::string> w;
    std::istringstream is(text);
    for (std::string s; is >> s;) w.push_back(s);
    return w;
}

namespace
{

bool sameFile(const std::string& a, const std::string& b)
{
    struct stat sa, sb;
    if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    std::error_code ea, eb;
    const auto ca = std::filesystem::weakly_canonical(a, ea), cb = std::filesystem::weakly_canonical(b, eb);
    return !ea && !eb && ca == cb;
}

} // namespace

void checkOutputIsNotAnInput(const std::string& output, const std::vector<std::string>& inputs)
{
    std::error_code ec;
    if (output.empty()) throw FatalError("-output: empty file name");
    if (std::filesystem::is_directory(output, ec))
        throw FatalError("-output " + output + " is a directory: give the file to write, e.g. " + output + "/fit.dat");
    for (const std::string& in : inputs)
        if (sameFile(output, in))
            throw FatalError("-output " + output + " is the input table " + in
                             + " (-files): writing it would overwrite the input; choose another output file");
}

void parseWhere(const std::string& text, std::string& column, scalar& value)
{
    const auto eq = text.find('=');
    char* end = nullptr;
    if (eq != std::string::npos && eq > 0)
    {
        column = text.substr(0, eq);
        const std::string v = text.substr(eq + 1);
        value = std::strtod(v.c_str(), &end);
        if (!v.empty() && end && *end == '\0' && std::isfinite(value)) return;
    }
    throw FatalError("-where '" + text + "': expected COLUMN=VALUE with a finite number, e.g. -where p=0.7");
}

FitData loadFitData(const FitDataRequest& r)
{
    if (r.files.empty()) throw FatalError("no input tables: give them with -files 'a.dat b.dat ...'");
    FitData d;
    d.xName = r.x;
    d.yName = r.y;
    d.sigmaName = r.sigma;
    d.groupName = r.group;
    d.files = r.files;
    for (const std::string& file : r.files)
    {
        const PlainTable t = readPlainTable(file);
        const std::size_t ix = t.columnIndex(r.x), iy = t.columnIndex(r.y);
        const std::size_t is = r.sigma.empty() ? 0 : t.columnIndex(r.sigma);
        const std::size_t ig = r.group.empty() ? 0 : t.columnIndex(r.group);
        const std::size_t iw = r.whereColumn.empty() ? 0 : t.columnIndex(r.whereColumn);
        if (d.xUnit.empty()) d.xUnit = t.units[ix];
        if (d.yUnit.empty()) d.yUnit = t.units[iy];
        for (const auto& row : t.rows)
        {
            if (!r.whereColumn.empty()
                && !(std::abs(row[iw] - r.whereValue) <= 1e-9 * std::max(std::abs(row[iw]), std::abs(r.whereValue))))
                continue;
            d.x.push_back(row[ix]);
            d.y.push_back(row[iy]);
            if (!r.sigma.empty()) d.sigma.push_back(row[is]);
            if (!r.group.empty()) d.group.push_back(row[ig]);
        }
    }
    if (d.x.empty())
        throw FatalError("no rows selected from the input tables"
                         + (r.whereColumn.empty() ? std::string() : " with -where " + r.whereColumn + "="
                                                                        + std::to_string(r.whereValue)));
    return d;
}

} // namespace packFoam
