#include "postProcessTimes.H"
#include "dictionary.H"
#include "error.H"
#include "stateIO.H"

#include <algorithm>

namespace packFoam
{

FunctionObjectList selectFunctionObjects(const Dictionary* functions, const std::string& func)
{
    if (func.empty()) return FunctionObjectList(functions);
    Dictionary wrapper("functions");
    if (functions && functions->isDict(func))
    {
        wrapper.setDict(func, functions->subDict(func));
    }
    else
    {
        const auto types = functionObjectTypes();
        if (std::find(types.begin(), types.end(), func) == types.end())
        {
            std::string known;
            for (const auto& t : types) known += " " + t;
            throw FatalError("-func " + func + ": no such entry in controlDict functions, and not a type (types:" + known + ")");
        }
        Dictionary d(func);
        d.set("type", func);
        wrapper.setDict(func, d);
    }
    // The `functions`-level format default applies to the one selected too.
    if (functions && functions->found("format") && !functions->isDict("format"))
        wrapper.set("format", functions->getWord("format", FunctionObject::formatNames()));
    if (functions) functions->markRead();
    return FunctionObjectList(&wrapper);
}

int postProcessTimes(const std::filesystem::path& caseDir, const std::vector<TimeDir>& times, FunctionObjectList& list,
                     const Box& box, const vector& gravity, const std::vector<scalar>& rho,
                     const CohesionEvaluator* cohesion)
{
    int n = 0;
    for (const TimeDir& t : times)
    {
        SolverState state = readSolverState(caseDir / t.name, "particles", false);
        if (state.cloud.empty()) continue;
        state.cloud.setMassFromDensity(rho);
        FunctionObjectState s;
        s.cloud = &state.cloud;
        s.box = &box;
        s.gravity = gravity;
        s.evaluateCohesion = cohesion;
        s.speciesNames = state.cloud.speciesNames();
        if (n == 0)
        {
            for (std::size_t k = 0; k < list.size(); ++k) list[k].open(caseDir, t.name, s, list[k].name() + "_postProcess");
        }
        for (std::size_t k = 0; k < list.size(); ++k) list[k].write(t.value, s);
        ++n;
    }
    return n;
}

} // namespace packFoam
