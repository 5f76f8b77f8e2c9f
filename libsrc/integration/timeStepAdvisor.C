#include "timeStepAdvisor.H"
#include "withContactModel.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace packFoam
{

namespace
{

scalar mass(const SpeciesProperties& s) { return s.material.rho * 4.0 / 3.0 * pi * std::pow(s.radius, 3); }

} // namespace

TimeStepAdvice adviseTimeStep(const InteractionProperties& ip, bool walls, scalar impactSpeed,
                              const TimeStepAdvisorSettings& st)
{
    return withContactModel(ip, [&](const auto& model, const auto& table) {
        return adviseTimeStep(ip.species(), model, table, walls, impactSpeed, st);
    });
}

TimeStepAdvice adviseTimeStep(const std::vector<SpeciesProperties>& species, const PairLimitsOf& limits,
                              const std::string& contactLabel, bool walls, scalar impactSpeed,
                              const TimeStepAdvisorSettings& st)
{
    TimeStepAdvice a;
    a.contactLabel = contactLabel;
    const scalar inf = std::numeric_limits<scalar>::infinity();
    a.rayleigh = a.contact = a.damping = a.rolling = a.cohesion = inf;
    std::string rayleighWho, contactWho, dampingWho, rollingWho, cohesionWho;
    const scalar v = std::max(impactSpeed, 1e-6);

    for (std::size_t s = 0; s < species.size(); ++s)
    {
        const auto& sp = species[s];
        const scalar G = sp.material.shearModulus();
        const scalar tR = pi * sp.radius * std::sqrt(sp.material.rho / G) / (0.1631 * sp.material.xi + 0.8766);
        if (st.cRayleigh * tR < a.rayleigh) { a.rayleigh = st.cRayleigh * tR; rayleighWho = sp.name; }
    }
    // The attraction: the well's stiffness, and the speed gained falling into it.
    auto cohesionSpeed = [&](const CohesionCoefficients* cc, scalar sumR, scalar mEff, scalar mMin, const std::string& who) {
        if (!st.cohesion || !cc || !cc->active()) return v;
        const scalar eps = LennardJonesGap::epsilonOf(*cc, sumR, mMin, st.gravity);
        const scalar k = LennardJonesGap::contactStiffness(sumR, eps);
        const scalar period = 2 * pi * std::sqrt(mEff / k);
        if (period / st.stepsPerContact < a.cohesion) { a.cohesion = period / st.stepsPerContact; cohesionWho = who; }
        const scalar gained = std::sqrt(2 * st.cohesionModel.wellDepth(sumR, eps) / mEff);
        a.cohesionSpeed = std::max(a.cohesionSpeed, gained);
        return std::sqrt(v * v + gained * gained);
    };
    auto consider = [&](int i, int j, scalar R, scalar m, scalar Rmin, scalar Imin, const std::string& who,
                        scalar vPair) {
        const PairLimits l = limits(i, j, R, m, vPair, Rmin, Imin);
        const scalar contact = l.contactTime / st.stepsPerContact;
        if (contact < a.contact) { a.contact = contact; contactWho = who; }
        if (l.damping < a.damping) { a.damping = l.damping; dampingWho = who; }
        if (l.rolling < a.rolling) { a.rolling = l.rolling; rollingWho = who; }
    };
    for (std::size_t i = 0; i < species.size(); ++i)
    {
        const scalar mi = mass(species[i]), Ri = species[i].radius;
        for (std::size_t j = i; j < species.size(); ++j)
        {
            const scalar mj = mass(species[j]), Rj = species[j].radius;
            const scalar Imin = std::min(0.4 * mi * Ri * Ri, 0.4 * mj * Rj * Rj);
            const std::string who = species[i].name + "-" + species[j].name;
            const scalar mEff = mi * mj / (mi + mj);
            const scalar vPair = cohesionSpeed(st.cohesion ? &st.cohesionTable.between(int(i), int(j)) : nullptr, Ri + Rj,
                                               mEff, std::min(mi, mj), who);
            consider(int(i), int(j), Ri * Rj / (Ri + Rj), mEff, std::min(Ri, Rj), Imin, who, vPair);
        }
        if (walls)
        {
            const std::string who = species[i].name + "-wall";
            const bool wallCohesion = st.cohesion && st.cohesionModel.walls;
            const scalar vWall = cohesionSpeed(wallCohesion ? &st.cohesionTable.withWall(int(i)) : nullptr, 2 * Ri, mi, mi, who);
            consider(int(i), -1, Ri, mi, Ri, 0.4 * mi * Ri * Ri, who, vWall);
        }
    }
    a.dtMax = std::min({a.rayleigh, a.contact, a.damping, a.rolling, a.cohesion});
    if (a.dtMax == a.rayleigh) a.limitedBy = "the Rayleigh time of " + rayleighWho;
    else if (a.dtMax == a.contact) a.limitedBy = "the " + contactLabel + " contact time of " + contactWho + " pairs";
    else if (a.dtMax == a.damping) a.limitedBy = "the normal damping of " + dampingWho + " pairs";
    else if (a.dtMax == a.rolling) a.limitedBy = "the viscous rolling resistance of " + rollingWho + " pairs";
    else a.limitedBy = "the cohesion well of " + cohesionWho + " pairs";
    return a;
}

std::string TimeStepAdvice::report() const
{
    std::ostringstream os;
    os.precision(4);
    os << "Time-step advisor: dt <= " << dtMax << " s, set by " << limitedBy << "\n"
       << "    Rayleigh " << rayleigh << " s, " << contactLabel << " contact " << contact << " s, damping " << damping << " s";
    if (std::isfinite(rolling)) os << ", rolling " << rolling << " s";
    if (std::isfinite(cohesion))
        os << ", cohesion well " << cohesion << " s (speed gained in the well up to " << cohesionSpeed << " m/s)";
    return os.str();
}

} // namespace packFoam
