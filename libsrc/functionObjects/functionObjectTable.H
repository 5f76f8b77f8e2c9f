// The function object types: one table of {typeName, factory} (functionObjectTable.C),
// so that a new type is its own file and one row there.
#pragma once

#include "functionObject.H"

namespace packFoam
{

struct FunctionObjectType
{
    const char* name;
    std::unique_ptr<FunctionObject> (*make)(const std::string& name, const Dictionary& dict);
};

const std::vector<FunctionObjectType>& functionObjectTable();

// type -> object; FatalIOError listing the types for an unknown one.
std::unique_ptr<FunctionObject> newFunctionObject(const std::string& name, const Dictionary& dict);
std::vector<std::string> functionObjectTypes();

} // namespace packFoam
