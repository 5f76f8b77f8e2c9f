// Time names and time directories, as OpenFOAM spells and sorts them.
//
// A time t (seconds) is named with C++'s general (%g-like) format at `precision`
// significant digits: 0, 0.001, 1e-05, 0.0010000001. The precision must be high enough
// that the name reads back as t to within a small fraction of the time step, so that
// names stay unique at dt = 1e-9 s: requiredTimePrecision() says how many digits that
// needs and Time raises its timePrecision to it (with a message).
//
// A time directory is a sub-directory of the case whose name parses completely as a
// finite number; `constant`, `system`, `0.orig`, hidden names (the staging directories
// of atomic writes start with '.') and plain files are not. Listings are sorted by value.
#pragma once

#include "primitives.H"

#include <filesystem>
#include <string>
#include <vector>

namespace packFoam
{

enum class TimeFormat { general, fixed, scientific };

// OpenFOAM's Time::timeName(t, precision); -0 and |t| < 1e-300 are named "0".
std::string timeName(scalar t, int precision = 6, TimeFormat format = TimeFormat::general);

// The largest precision any time name may need (17 digits always round-trip a double).
constexpr int maxTimePrecision = 17;

// The least precision >= `precision` whose name of t reads back within
// max(1e-4*deltaT, 8 eps |t|) of t (deltaT <= 0: read back exactly to rounding).
int requiredTimePrecision(scalar t, scalar deltaT, int precision,
                          TimeFormat format = TimeFormat::general);

// The value of a time name, or false if `name` is not a complete finite number.
bool parseTimeName(const std::string& name, scalar& value);

struct TimeDir
{
    std::string name;
    scalar value = 0;
};

// Time directories of a case, sorted by value (ties by name).
std::vector<TimeDir> timeDirectories(const std::filesystem::path& caseDir);

// A -time argument: comma-separated items, each a value `0.01` or an inclusive range
// `0:0.02`, `:0.01` (up to), `0.01:` (from). FatalError for a malformed item.
class TimeRanges
{
public:
    struct Item
    {
        bool exact = true;       // a single value
        bool hasLower = false;
        bool hasUpper = false;
        scalar lower = 0;
        scalar upper = 0;
    };

    TimeRanges() = default;
    static TimeRanges parse(const std::string& text);

    const std::vector<Item>& items() const { return items_; }
    bool empty() const { return items_.empty(); }

    // The selected subset of `times` (sorted as given): times inside any range, and for
    // each single value the time equal to it or, if none is, the nearest one (OpenFOAM).
    std::vector<TimeDir> select(const std::vector<TimeDir>& times) const;

private:
    std::vector<Item> items_;
};

// OpenFOAM's timeSelector:
//   latestTime            only the latest time (0 too if it is the only one)
//   else ranges non-empty the times the ranges select
//   else                  all times
//   then noZero           removes time 0 (except from -latestTime)
std::vector<TimeDir> selectTimes(const std::vector<TimeDir>& times, const TimeRanges& ranges,
                                 bool latestTime, bool noZero);

class argList;
// The selection the -time / -latestTime / -noZero options of `args` make in its case.
std::vector<TimeDir> selectTimes(const argList& args);

} // namespace packFoam
