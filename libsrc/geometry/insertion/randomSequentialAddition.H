// Random sequential addition (RSA): spheres are placed one at a time at uniformly random
// centres inside a region of the box; a trial that would overlap a placed sphere (or come
// closer than minGap) is rejected and redrawn, up to maxAttempts trials per sphere.
//
// - order largestFirst (the paper: "the bigger particles were randomly put into the box
//   before the smaller ones") or random (the order of the given radii shuffled).
// - Walls: every sphere lies inside the region, with minGap to each region face that is not
//   a periodic side spanned by the region. Periodic sides: centres are uniform over the
//   period and overlaps are tested by minimum image.
// - Overlap queries use SphereGrid (multi-level cells, fast for size ratio 1/4 and below).
// - RSA saturates near phi = 0.38 for equal spheres in bulk (Torquato et al. 2006: 0.3841),
//   less near walls; a target above what it reaches, a sphere larger than the region or
//   an exhausted maxAttempts throws a FatalError saying how many spheres were placed, the
//   fraction reached and what to change.
// Units: metres.
#pragma once

#include "box.H"

#include <cstdint>
#include <string>
#include <vector>

namespace packFoam
{

class Random;

struct InsertionSettings
{
    enum class Order { largestFirst, random };
    Order order = Order::largestFirst;
    std::int64_t maxAttempts = 100000; // trial positions per sphere
    scalar minGap = 0;                 // surface gap to other spheres and to region faces [m]
};

struct InsertionResult
{
    std::vector<vector> position;    // centre of sphere i (same index as the radii given)
    std::int64_t attempts = 0;       // trial positions drawn, all spheres
    std::int64_t maxAttemptsOneSphere = 0;
    std::uint64_t pairChecks = 0;    // distance tests in the grid
    scalar solidVolume = 0;          // sum of 4/3 pi R^3 [m^3]
    scalar regionVolume = 0;         // [m^3]
    scalar seconds = 0;              // wall time of the insertion
    int gridLevels = 0;
    scalar solidFraction() const { return regionVolume > 0 ? solidVolume / regionVolume : 0; }
};

class RandomSequentialAddition
{
public:
    // region must lie inside the box (FatalError otherwise).
    RandomSequentialAddition(const Box& box, const AxisAlignedBox& region,
                             const InsertionSettings& settings);

    // Place every sphere; FatalError (nothing returned) if the target cannot be reached.
    InsertionResult insert(const std::vector<scalar>& radius, Random& rng) const;

    // The order spheres are tried in (indices into radius); consumes rng for `random`.
    std::vector<std::size_t> insertionOrder(const std::vector<scalar>& radius, Random& rng) const;

    static InsertionSettings::Order orderFromWord(const std::string& word);
    static std::string word(InsertionSettings::Order order);

private:
    const Box& box_;
    AxisAlignedBox region_;
    InsertionSettings settings_;
    bool spansPeriodic_[3];
};

} // namespace packFoam
