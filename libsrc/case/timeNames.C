#include "timeNames.H"

#include "argList.H"
#include "error.H"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace packFoam
{

namespace fs = std::filesystem;

std::string timeName(scalar t, int precision, TimeFormat format)
{
    if (std::abs(t) < 1e-300) return "0";
    std::ostringstream os;
    switch (format)
    {
    case TimeFormat::general: os.unsetf(std::ios_base::floatfield); break;
    case TimeFormat::fixed: os.setf(std::ios_base::fixed, std::ios_base::floatfield); break;
    case TimeFormat::scientific:
        os.setf(std::ios_base::scientific, std::ios_base::floatfield);
        break;
    }
    os.precision(std::max(1, std::min(precision, maxTimePrecision)));
    os << t;
    return os.str();
}

bool parseTimeName(const std::string& name, scalar& value)
{
    if (name.empty()) return false;
    const char c = name[0];
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.'))
        return false;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(name.c_str(), &end);
    if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) return false;
    value = v;
    return true;
}

int requiredTimePrecision(scalar t, scalar deltaT, int precision, TimeFormat format)
{
    const scalar eps = std::numeric_limits<scalar>::epsilon();
    const scalar tol = std::max(deltaT > 0 ? 1e-4 * deltaT : 0.0, 8 * eps * std::abs(t));
    int p = std::max(1, precision);
    for (; p < maxTimePrecision; ++p)
    {
        scalar back = 0;
        parseTimeName(timeName(t, p, format), back);
        if (std::abs(back - t) <= tol) break;
    }
    return p;
}

std::vector<TimeDir> timeDirectories(const fs::path& caseDir)
{
    std::vector<TimeDir> times;
    std::error_code ec;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec))
    {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code ec2;
        if (!it->is_directory(ec2)) continue;
        scalar v = 0;
        if (!parseTimeName(name, v)) continue;
        times.push_back({name, v});
    }
    std::sort(times.begin(), times.end(), [](const TimeDir& a, const TimeDir& b) {
        return a.value < b.value || (a.value == b.value && a.name < b.name);
    });
    return times;
}

namespace
{

scalar parseNumber(const std::string& text, const std::string& whole)
{
    scalar v = 0;
    if (!parseTimeName(text, v))
        throw FatalError("-time '" + whole + "': '" + text
                         + "' is not a time (expected e.g. 0.01, 0:0.02, :0.01, 0.01:, 0,0.01)");
    return v;
}

bool sameTime(scalar a, scalar b)
{
    return std::abs(a - b) <= 1e-12 * std::max({std::abs(a), std::abs(b), 1e-300}) + 1e-300;
}

} // namespace

TimeRanges TimeRanges::parse(const std::string& text)
{
    TimeRanges r;
    std::string item;
    std::istringstream is(text);
    while (std::getline(is, item, ','))
    {
        // Trim blanks.
        const auto b = item.find_first_not_of(" \t");
        const auto e = item.find_last_not_of(" \t");
        item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
        if (item.empty()) continue;
        Item it;
        const auto colon = item.find(':');
        if (colon == std::string::npos)
        {
            it.exact = true;
            it.hasLower = it.hasUpper = true;
            it.lower = it.upper = parseNumber(item, text);
        }
        else
        {
            if (item.find(':', colon + 1) != std::string::npos)
                throw FatalError("-time '" + text + "': '" + item + "' has more than one ':'");
            it.exact = false;
            const std::string lo = item.substr(0, colon), hi = item.substr(colon + 1);
            if (lo.empty() && hi.empty())
                throw FatalError("-time '" + text + "': ':' needs a lower or an upper bound");
            if (!lo.empty()) { it.hasLower = true; it.lower = parseNumber(lo, text); }
            if (!hi.empty()) { it.hasUpper = true; it.upper = parseNumber(hi, text); }
            if (it.hasLower && it.hasUpper && it.lower > it.upper)
                throw FatalError("-time '" + text + "': range '" + item + "' is empty (lower > upper)");
        }
        r.items_.push_back(it);
    }
    if (r.items_.empty()) throw FatalError("-time '" + text + "': no times given");
    return r;
}

std::vector<TimeDir> TimeRanges::select(const std::vector<TimeDir>& times) const
{
    std::vector<bool> chosen(times.size(), false);
    for (const Item& it : items_)
    {
        if (it.exact)
        {
            std::size_t nearest = times.size();
            scalar best = std::numeric_limits<scalar>::max();
            bool hit = false;
            for (std::size_t i = 0; i < times.size(); ++i)
            {
                if (sameTime(times[i].value, it.lower)) { chosen[i] = true; hit = true; }
                const scalar d = std::abs(times[i].value - it.lower);
                if (d < best) { best = d; nearest = i; }
            }
            if (!hit && nearest < times.size()) chosen[nearest] = true;
            continue;
        }
        for (std::size_t i = 0; i < times.size(); ++i)
        {
            const scalar v = times[i].value;
            const bool aboveLower = !it.hasLower || v > it.lower || sameTime(v, it.lower);
            const bool belowUpper = !it.hasUpper || v < it.upper || sameTime(v, it.upper);
            if (aboveLower && belowUpper) chosen[i] = true;
        }
    }
    std::vector<TimeDir> out;
    for (std::size_t i = 0; i < times.size(); ++i)
        if (chosen[i]) out.push_back(times[i]);
    return out;
}

std::vector<TimeDir> selectTimes(const std::vector<TimeDir>& times, const TimeRanges& ranges,
                                 bool latestTime, bool noZero)
{
    if (times.empty()) return {};
    if (latestTime) return {times.back()};
    std::vector<TimeDir> out = ranges.empty() ? times : ranges.select(times);
    if (noZero)
    {
        out.erase(std::remove_if(out.begin(), out.end(),
                                 [](const TimeDir& t) { return t.value == 0; }),
                  out.end());
    }
    return out;
}

std::vector<TimeDir> selectTimes(const argList& args)
{
    TimeRanges ranges;
    if (args.found("time")) ranges = TimeRanges::parse(args.get("time"));
    return selectTimes(timeDirectories(args.caseDir()), ranges, args.found("latestTime"),
                       args.found("noZero"));
}

} // namespace packFoam
