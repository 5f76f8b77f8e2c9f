#include "functionObjectTable.H"
#include "dictionary.H"

#include "packingDensityFunctionObject.H"
#include "coordinationFunctionObject.H"
#include "energyFunctionObject.H"
#include "cohesionRatioFunctionObject.H"
#include "contactStatisticsFunctionObject.H"
#include "settleControlFunctionObject.H"

namespace packFoam
{

namespace
{

template<class T>
FunctionObjectType row()
{
    return {T::typeName, [](const std::string& name, const Dictionary& d) -> std::unique_ptr<FunctionObject> {
                return std::make_unique<T>(name, d);
            }};
}

} // namespace

const std::vector<FunctionObjectType>& functionObjectTable()
{
    static const std::vector<FunctionObjectType> table{
        row<PackingDensityFO>(),
        row<CoordinationFO>(),
        row<EnergyFO>(),
        row<CohesionRatioFO>(),
        row<ContactStatisticsFO>(),
        row<SettleControlFO>(),
    };
    return table;
}

std::vector<std::string> functionObjectTypes()
{
    std::vector<std::string> names;
    for (const auto& t : functionObjectTable()) names.push_back(t.name);
    return names;
}

std::unique_ptr<FunctionObject> newFunctionObject(const std::string& name, const Dictionary& d)
{
    const std::string t = d.getWord("type", functionObjectTypes());
    for (const auto& row : functionObjectTable())
        if (t == row.name) return row.make(name, d);
    throw FatalIOError("unknown function object type " + t, d.file(), d.line()); // getWord refused it already
}

} // namespace packFoam
