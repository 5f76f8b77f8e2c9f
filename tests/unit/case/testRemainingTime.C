// RemainingTime (the progress line's time left): exact for a constant cost without gravity;
// for a cost that follows its growth model the estimate learns the growth and is within a
// few percent; the current speed alone (the old estimate) is off by far more.
#include "remainingTime.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace packFoam;

namespace
{

// Reports every `every` steps of a run of `steps` steps of dt, whose cost per step is
// cost(t); returns the estimates' worst relative error over the reports with more than a
// tenth of the run left (and, in `naive`, that of the current speed alone).
template<class Cost>
double worstError(RemainingTime& r, double dt, long steps, long every, Cost cost, double* naive = nullptr)
{
    std::vector<double> wall(steps + 1, 0.0);
    for (long n = 1; n <= steps; ++n) wall[n] = wall[n - 1] + cost((n - 0.5) * dt);
    const double endTime = steps * dt;
    double worst = 0, worstNaive = 0;
    r.sample(0, 0, 0);
    for (long n = every; n <= steps; n += every)
    {
        r.sample(wall[n], n * dt, n);
        const double actual = wall[steps] - wall[n];
        if (actual < 0.1 * wall[steps]) continue;
        worst = std::max(worst, std::abs(r.secondsLeft(endTime, dt) - actual) / actual);
        const double speed = wall[n] / n;
        worstNaive = std::max(worstNaive, std::abs(speed * (steps - n) - actual) / actual);
    }
    if (naive) *naive = worstNaive;
    return worst;
}

} // namespace

TEST(RemainingTime, ConstantCostWithoutGravityIsExact)
{
    RemainingTime r(0);
    EXPECT_LT(worstError(r, 1e-8, 200000, 1000, [](double) { return 2e-4; }), 1e-9);
}

TEST(RemainingTime, NothingKnownBeforeTheFirstInterval)
{
    RemainingTime r(6.4e-3);
    EXPECT_EQ(r.secondsLeft(1e-2, 1e-8), 0);
    r.sample(0, 0, 0);
    EXPECT_EQ(r.secondsLeft(1e-2, 1e-8), 0);
}

TEST(RemainingTime, LearnsTheGrowthOfAFormingPile)
{
    // The model's own shape with k = 3.5 (the prior is 2.5): within 20% throughout, within
    // 3% once the growth is measured; the current speed alone is off by more than 45%.
    const double tFall = 6.4e-3, dt = 2.256e-8;
    const long steps = long(1e-2 / dt);
    auto cost = [&](double t) { return 1.6e-4 * (1 + 3.5 * std::max(0.0, std::min(t / tFall, 2.0) - 0.4)); };
    RemainingTime r(tFall);
    double naive = 0;
    EXPECT_LT(worstError(r, dt, steps, 5000, cost, &naive), 0.2);
    EXPECT_GT(naive, 0.45);
    RemainingTime late(tFall);
    late.sample(0, 0, 0);
    double wall = 0;
    long n = 0;
    for (; n * dt < 0.9 * tFall; n += 5000)
    {
        for (long k = n; k < n + 5000; ++k) wall += cost((k + 0.5) * dt);
        late.sample(wall, (n + 5000) * dt, n + 5000);
    }
    n += 5000;
    double actual = 0;
    for (long k = n; k < steps; ++k) actual += cost((k + 0.5) * dt);
    EXPECT_NEAR(late.secondsLeft(steps * dt, dt) / actual, 1.0, 0.03);
}
