#include "randomSequentialAddition.H"

#include "error.H"
#include "random.H"
#include "sphereGrid.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

namespace packFoam
{

namespace
{

std::string fmt(double v, int precision = 4)
{
    std::ostringstream os;
    os.precision(precision);
    os << v;
    return os.str();
}

constexpr double rsaSaturation = 0.3841; // equal spheres, bulk 3D (Torquato, Uche, Stillinger 2006)
constexpr double closePacking = 0.7405;  // pi / sqrt(18)

} // namespace

InsertionSettings::Order RandomSequentialAddition::orderFromWord(const std::string& w)
{
    return w == "random" ? InsertionSettings::Order::random : InsertionSettings::Order::largestFirst;
}

std::string RandomSequentialAddition::word(InsertionSettings::Order o)
{
    return o == InsertionSettings::Order::random ? "random" : "largestFirst";
}

RandomSequentialAddition::RandomSequentialAddition(const Box& box, const AxisAlignedBox& region,
                                                   const InsertionSettings& settings)
    : box_(box), region_(region), settings_(settings)
{
    const scalar tol = 1e-12 * box.span().maxCoeff();
    for (int a = 0; a < 3; ++a)
    {
        if (region.min[a] < box.min()[a] - tol || region.max[a] > box.max()[a] + tol
            || !(region.max[a] > region.min[a]))
        {
            throw FatalError("insertion region " + region.str() + " must be a non-empty box inside "
                             + box.describe());
        }
        spansPeriodic_[a] = box.periodic(a) && region.min[a] <= box.min()[a] + tol
                            && region.max[a] >= box.max()[a] - tol;
    }
    if (settings_.maxAttempts < 1) throw FatalError("insertion: maxAttempts must be at least 1");
    if (settings_.minGap < 0) throw FatalError("insertion: minGap must not be negative");
}

std::vector<std::size_t> RandomSequentialAddition::insertionOrder(const std::vector<scalar>& radius,
                                                                  Random& rng) const
{
    std::vector<std::size_t> order(radius.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    if (settings_.order == InsertionSettings::Order::largestFirst)
    {
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });
    }
    else
    {
        for (std::size_t i = order.size(); i > 1; --i)
            std::swap(order[i - 1], order[std::size_t(rng.integer(i))]);
    }
    return order;
}

InsertionResult RandomSequentialAddition::insert(const std::vector<scalar>& radius, Random& rng) const
{
    const auto t0 = std::chrono::steady_clock::now();
    InsertionResult res;
    res.regionVolume = region_.volume();
    res.position.assign(radius.size(), vector::Zero());
    const scalar gap = settings_.minGap;

    scalar rMax = 0;
    for (scalar r : radius)
    {
        if (!(r > 0) || !std::isfinite(r)) throw FatalError("insertion: radius " + fmt(r) + " m is not positive");
        rMax = std::max(rMax, r);
        res.solidVolume += 4.0 / 3.0 * pi * r * r * r;
    }
    const double target = res.solidFraction();
    const std::string what = std::to_string(radius.size()) + " spheres (solid fraction "
                             + fmt(target) + " of region " + region_.str() + ")";

    // A sphere larger than the region, or one that sees its own periodic image.
    for (int a = 0; a < 3; ++a)
    {
        const scalar L = region_.max[a] - region_.min[a];
        if (!spansPeriodic_[a] && 2 * (rMax + gap) > L)
        {
            throw FatalError("initPack: cannot insert " + what + ": the largest sphere (R = "
                             + fmt(rMax * 1e6) + " um, minGap " + fmt(gap * 1e6)
                             + " um) does not fit across axis " + std::string(1, char('x' + a))
                             + " of the region (" + fmt(L * 1e6) + " um). Placed 0, fraction reached 0. "
                             "Enlarge the region (smaller wallOffset or a bigger box) or use smaller radii.");
        }
        if (spansPeriodic_[a] && 2 * (2 * rMax + gap) >= L)
        {
            throw FatalError("initPack: cannot insert " + what + ": periodic axis "
                             + std::string(1, char('x' + a)) + " (" + fmt(L * 1e6)
                             + " um) must exceed twice the largest contact distance 2 (2 R + minGap) = "
                             + fmt(2 * (2 * rMax + gap) * 1e6) + " um (minimum image). Enlarge the box.");
        }
    }
    if (target >= closePacking)
    {
        throw FatalError("initPack: cannot insert " + what + ": the target exceeds close packing ("
                         + fmt(closePacking) + "). Placed 0, fraction reached 0. Reduce nParticles or "
                         "the radii, or enlarge the region.");
    }

    SphereGrid grid(box_, radius, gap);
    res.gridLevels = grid.nLevels();
    const std::vector<std::size_t> order = insertionOrder(radius, rng);

    scalar placedVolume = 0;
    std::size_t placed = 0;
    for (std::size_t idx : order)
    {
        const scalar r = radius[idx];
        vector lo, hi;
        for (int a = 0; a < 3; ++a)
        {
            if (spansPeriodic_[a]) { lo[a] = box_.min()[a]; hi[a] = box_.max()[a]; }
            else { lo[a] = region_.min[a] + r + gap; hi[a] = region_.max[a] - r - gap; }
        }
        bool ok = false;
        std::int64_t n = 0;
        vector c;
        while (n < settings_.maxAttempts)
        {
            ++n;
            for (int a = 0; a < 3; ++a) c[a] = lo[a] + (hi[a] - lo[a]) * rng.uniform01();
            if (!grid.overlaps(c, r)) { ok = true; break; }
        }
        res.attempts += n;
        res.maxAttemptsOneSphere = std::max(res.maxAttemptsOneSphere, n);
        if (!ok)
        {
            const double reached = placedVolume / res.regionVolume;
            std::string hint = "Raise maxAttempts (now " + std::to_string(settings_.maxAttempts)
                               + "), reduce nParticles, enlarge the region, or lower minGap";
            if (target > 0.9 * rsaSaturation)
            {
                hint += "; random sequential addition saturates near " + fmt(rsaSaturation)
                        + " for equal spheres (lower near walls): for a denser start insert at a lower "
                          "fraction and let packFoam settle the pile";
            }
            throw FatalError("initPack: cannot insert " + what + ": sphere " + std::to_string(placed + 1)
                             + " (R = " + fmt(r * 1e6) + " um) found no free place in "
                             + std::to_string(settings_.maxAttempts) + " attempts. Placed "
                             + std::to_string(placed) + " of " + std::to_string(radius.size())
                             + ", solid fraction reached " + fmt(reached) + " (target " + fmt(target)
                             + "). " + hint + ".");
        }
        grid.insert(c, r);
        res.position[idx] = c;
        placedVolume += 4.0 / 3.0 * pi * r * r * r;
        ++placed;
    }
    res.pairChecks = grid.pairChecks();
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

} // namespace packFoam
