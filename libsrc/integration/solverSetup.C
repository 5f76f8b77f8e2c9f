#include "solverSetup.H"
#include "Time.H"
#include "dictionary.H"
#include "messageStream.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace packFoam
{

SpeciesRadii speciesRadii(const ParticleCloud& c)
{
    const std::size_t n = std::max<std::size_t>(1, c.nSpecies());
    SpeciesRadii r;
    r.mean.assign(n, 0);
    r.min.assign(n, 0);
    r.max.assign(n, 0);
    std::vector<long> count(n, 0);
    for (std::size_t p = 0; p < c.size(); ++p)
    {
        const std::size_t t = std::size_t(c.typeId()[p]);
        const scalar R = c.radius()[p];
        r.mean[t] += R;
        r.min[t] = count[t] ? std::min(r.min[t], R) : R;
        r.max[t] = std::max(r.max[t], R);
        ++count[t];
    }
    for (std::size_t t = 0; t < n; ++t)
    {
        if (count[t] == 0)
        {
            // A species with no particles (yet): take the overall mean so the table is complete.
            scalar sum = 0;
            for (scalar R : c.radius()) sum += R;
            r.mean[t] = r.min[t] = r.max[t] = sum / scalar(c.size());
        }
        else
        {
            r.mean[t] /= scalar(count[t]);
        }
    }
    return r;
}

scalar expectedImpactSpeed(const SolverControls& controls, const ParticleCloud& cloud, const Box& box,
                           const vector& g)
{
    if (controls.impactSpeed > 0) return controls.impactSpeed;
    const scalar gmag = g.norm();
    scalar H = 0;
    if (gmag > 0)
        for (int a = 0; a < 3; ++a) H += std::abs(g[a] / gmag) * box.span()[a];
    scalar v = std::sqrt(2 * gmag * H);
    scalar vmax = 0;
    for (const vector& U : cloud.U()) vmax = std::max(vmax, U.norm());
    if (vmax > v)
        warning("particles move at up to " + std::to_string(vmax) + " m/s, faster than free fall over the box ("
                + std::to_string(v) + " m/s): set solver.impactSpeed so the time-step advisor sees it");
    if (v <= 0) v = std::max(vmax, 1e-3);
    return v;
}

void chooseDeltaT(Time& runTime, const TimeStepAdvice& advice, const SolverControls& controls)
{
    if (runTime.deltaTIsAuto())
    {
        runTime.setDeltaT(advice.dtMax);
        Info() << "deltaT auto: " << advice.dtMax << " s\n";
        return;
    }
    const scalar dt = runTime.deltaT();
    if (dt > advice.dtMax * (1 + 1e-12))
    {
        std::ostringstream os;
        os.precision(4);
        os << "deltaT " << dt << " s in " << (runTime.systemDir() / "controlDict").string()
           << " is above the time-step advisor's limit " << advice.dtMax << " s, set by " << advice.limitedBy
           << " (" << dt / advice.dtMax << " x too large).\n    " << advice.report()
           << "\n    Use 'adjustTimeStep yes;' (the advisor's step), a deltaT <= " << advice.dtMax
           << " s, or 'timeStepCheck warn;' to run anyway.";
        if (controls.timeStepCheckError) throw FatalError(os.str());
        warning(os.str());
    }
}

} // namespace packFoam
