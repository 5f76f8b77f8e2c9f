#include "lennardJonesGap.H"
#include "dictionary.H"

#include <sstream>

namespace packFoam
{

void LennardJonesGap::readSettings(const Dictionary& d)
{
    cutoff = d.getOrDefault<scalar>("cutoff", 3);
    if (!(cutoff > 1)) d.fail("cutoff", "cutoff is rc / (Ri + Rj) and must be > 1 (the paper's 3)");
    const std::string ct = d.getWordOrDefault("cutoffTreatment", {"plain", "shiftedForce"}, "plain");
    cutoffTreatment = ct == "plain" ? CutoffTreatment::plain : CutoffTreatment::shiftedForce;
    walls = d.getOrDefault<bool>("walls", false);
    if (d.getOrDefault<bool>("coulombLimit", false))
        d.fail("coulombLimit", "coulombLimit yes is not implemented: the gap-activated attraction is zero inside "
                               "contact (Eq 9), so it never adds to |Fn| in the Coulomb limit (the paper's choice); "
                               "see doc/cohesion.md");
    skin = d.getDimensionedOrDefault<scalar>("skin", dimLength, 0);
    if (skin < 0) d.fail("skin", "the cohesion list skin must be >= 0 (0: 0.1 x the smallest diameter x min(updateInterval, 5))");
    updateInterval = d.getOrDefault<int>("updateInterval", 1);
    if (updateInterval < 1) d.fail("updateInterval", "updateInterval (steps between cohesion evaluations) must be >= 1");
    const std::string um = d.getWordOrDefault("updateMode", {"impulse", "held"}, "impulse");
    updateMode = um == "impulse" ? UpdateMode::impulse : UpdateMode::held;
}

std::string LennardJonesGap::describe() const
{
    std::ostringstream os;
    os << "Cohesion lennardJonesGap: cutoff " << cutoff << " (Ri + Rj), "
       << (cutoffTreatment == CutoffTreatment::plain ? "plain" : "shiftedForce") << " cutoff, walls "
       << (walls ? "on" : "off") << ", update every " << updateInterval << " step(s)"
       << (updateInterval > 1 ? (updateMode == UpdateMode::impulse ? " (impulse)" : " (held)") : "");
    return os.str();
}

} // namespace packFoam
