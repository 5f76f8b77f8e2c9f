#include "stabilityGuard.H"

#include "dictionary.H"

#include <cmath>
#include <sstream>

namespace packFoam
{

void writeEnergyBaseline(const std::filesystem::path& timeDir, const EnergyState& e)
{
    Dictionary d("stabilityGuard");
    d.setTokens("translational", toTokens(e.translational, 17));
    d.setTokens("rotational", toTokens(e.rotational, 17));
    d.setTokens("gravitational", toTokens(e.gravitational, 17));
    std::filesystem::create_directories(timeDir / "uniform");
    d.writeFile(timeDir / "uniform" / "stabilityGuard", "dictionary", "stabilityGuard");
}

std::optional<EnergyState> readEnergyBaseline(const std::filesystem::path& timeDir)
{
    const std::filesystem::path f = timeDir / "uniform" / "stabilityGuard";
    std::error_code ec;
    if (!std::filesystem::exists(f, ec)) return std::nullopt;
    const Dictionary d = Dictionary::readFile(f);
    EnergyState e;
    e.translational = d.get<scalar>("translational");
    e.rotational = d.get<scalar>("rotational");
    e.gravitational = d.get<scalar>("gravitational");
    for (const char* k : {"translational", "rotational"})
        if (!(d.get<scalar>(k) >= 0) || !std::isfinite(d.get<scalar>(k))) d.fail(k, "an energy must be finite and >= 0");
    if (!std::isfinite(e.gravitational)) d.fail("gravitational", "must be finite");
    return e;
}

EnergyState energies(const ParticleCloud& c, const vector& g, const vector& floorPoint)
{
    EnergyState e;
    const scalar gmag = g.norm();
    const vector up = gmag > 0 ? vector(-g / gmag) : vector(vector::Zero());
    scalar kt = 0, kr = 0, ug = 0;
    const std::size_t n = c.size();
#pragma omp parallel for reduction(+ : kt, kr, ug) schedule(static) if (n > 4096)
    for (std::size_t p = 0; p < n; ++p)
    {
        kt += 0.5 * c.mass()[p] * c.U()[p].squaredNorm();
        kr += 0.5 * c.inertia()[p] * c.omega()[p].squaredNorm();
        ug += c.mass()[p] * gmag * (c.position()[p] - floorPoint).dot(up);
    }
    e.translational = kt;
    e.rotational = kr;
    e.gravitational = ug;
    return e;
}

namespace
{
[[noreturn]] void fail(const std::string& what, label particle, scalar time, scalar dt,
                       const std::function<scalar()>& safeDt, const std::string& advice)
{
    std::ostringstream os;
    os.precision(6);
    os << "the run went unstable at time " << time << " s: " << what;
    if (particle >= 0) os << " (particle origId " << particle << ")";
    os << ".\n    deltaT = " << dt << " s; the time-step advisor's safe deltaT at the current speeds is " << safeDt() << " s.\n    "
       << advice << "\n    Nothing was written for this time; the last time directory is the last good state.";
    throw StabilityError(os.str());
}
} // namespace

void checkStability(const ParticleCloud& c, const GuardSettings& s, scalar maxOverlapRatio, long maxOverlapParticle,
                    const EnergyState& now, const EnergyState& start, scalar dt,
                    const std::function<scalar()>& safeDt, scalar time)
{
    const std::size_t n = c.size();
    for (std::size_t p = 0; p < n; ++p)
    {
        if (!c.position()[p].allFinite() || !c.U()[p].allFinite() || !c.omega()[p].allFinite())
            fail("particle state is NaN or Inf", c.origId()[p], time, dt, safeDt,
                 "Reduce deltaT (or use adjustTimeStep yes: the advisor's step) and check the damping and stiffness.");
    }
    if (maxOverlapRatio > s.maxOverlapRatio)
    {
        std::ostringstream w;
        w << "overlap reached " << maxOverlapRatio << " of the smaller radius (limit maxOverlapRatio "
          << s.maxOverlapRatio << ")";
        fail(w.str(), maxOverlapParticle, time, dt, safeDt,
             "Contacts are too soft for the impact speed, or deltaT is too large.");
    }
    if (s.maxSpeed > 0)
    {
        for (std::size_t p = 0; p < n; ++p)
        {
            const scalar v = c.U()[p].norm();
            if (v > s.maxSpeed)
            {
                std::ostringstream w;
                w << "speed " << v << " m/s exceeds maxSpeed " << s.maxSpeed << " m/s";
                fail(w.str(), c.origId()[p], time, dt, safeDt, "Energy is being created: reduce deltaT.");
            }
        }
    }
    if (s.energyCheck && s.energyTolerance >= 0)
    {
        const scalar e0 = start.total(), e = now.total();
        if (e > e0 * (1 + s.energyTolerance) && e - e0 > 1e-30)
        {
            std::ostringstream w;
            w << "kinetic + gravitational energy grew from " << e0 << " J to " << e << " J (+"
              << 100 * (e - e0) / e0 << "%, tolerance " << 100 * s.energyTolerance << "%)";
            fail(w.str(), -1, time, dt, safeDt, "A dissipative system cannot gain energy: reduce deltaT.");
        }
    }
}

} // namespace packFoam
