#include "solverControls.H"

namespace packFoam
{

SolverControls SolverControls::read(const Dictionary& cd)
{
    SolverControls c;
    c.timeStepCheckError = cd.getWordOrDefault("timeStepCheck", {"error", "warn"}, "error") == "error";
    static const Dictionary empty;
    const Dictionary* sp = cd.findDict("solver");
    const Dictionary& s = sp ? *sp : empty;
    c.skin = s.getDimensionedOrDefault<scalar>("skin", dimLength, 0);
    c.resortInterval = s.getOrDefault<label>("resortInterval", 1000);
    c.reportInterval = s.getOrDefault<label>("reportInterval", 1000);
    c.checkInterval = s.getOrDefault<label>("checkInterval", 100);
    c.impactSpeed = s.getDimensionedOrDefault<scalar>("impactSpeed", dimVelocity, 0);
    c.nThreads = s.getOrDefault<int>("nThreads", 0);
    c.parallelThreshold = s.getOrDefault<label>("parallelThreshold", 2048);
    c.adaptiveThreads = s.getWordOrDefault("threadPolicy", {"adaptive", "fixed"}, "adaptive") == "adaptive";
    if (c.parallelThreshold < 0) s.fail("parallelThreshold", "parallelThreshold must be >= 0");
    c.advisor.cRayleigh = s.getOrDefault<scalar>("cRayleigh", 0.2);
    c.advisor.stepsPerContact = s.getOrDefault<scalar>("stepsPerContact", 50);
    if (c.skin < 0) s.fail("skin", "skin must be >= 0");
    if (c.reportInterval < 1) s.fail("reportInterval", "reportInterval must be >= 1");
    if (c.checkInterval < 1) s.fail("checkInterval", "checkInterval must be >= 1");
    if (!(c.advisor.cRayleigh > 0 && c.advisor.cRayleigh <= 1)) s.fail("cRayleigh", "cRayleigh must lie in (0, 1]");
    if (!(c.advisor.stepsPerContact >= 5)) s.fail("stepsPerContact", "stepsPerContact must be >= 5");
    if (const Dictionary* g = s.findDict("stability"))
    {
        c.guards.maxOverlapRatio = g->getOrDefault<scalar>("maxOverlapRatio", 0.05);
        c.guards.maxSpeed = g->getDimensionedOrDefault<scalar>("maxSpeed", dimVelocity, 0);
        c.guards.energyTolerance = g->getOrDefault<scalar>("energyTolerance", 0.01);
    }
    if (sp) sp->warnUnread();
    return c;
}

} // namespace packFoam
