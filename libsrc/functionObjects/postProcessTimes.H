// After the fact: the function objects over saved time directories
// (`packFoam -postProcess [-func NAME] [-latestTime | -time RANGES]`). Each time directory is
// read (lagrangian state, masses from the species densities), and every object computes from
// the state alone: its own contact list, and the cohesion field the solver evaluates on its
// own cohesion list (with the case's cohesion model), so the numbers equal the run-time ones at the same state (the sliding fraction,
// which needs the solver's history, is NaN). Output:
// postProcessing/<name>/<firstTime>/<name>_postProcess.dat, so a run-time series in the same
// folder is never overwritten.
#pragma once

#include "functionObjects.H"
#include "timeNames.H"

#include <filesystem>
#include <string>
#include <vector>

namespace packFoam
{

class Dictionary;

// The objects to run: the controlDict entry `func` names (or, if there is none of that name
// and `func` is a type, that type with its defaults); every entry when `func` is empty.
FunctionObjectList selectFunctionObjects(const Dictionary* functions, const std::string& func);

// Returns the number of time directories processed.
// density: each species' density [kg/m^3] (masses); cohesion: the case's cohesion field
// evaluator (null: no cohesion), supplied by the solver.
int postProcessTimes(const std::filesystem::path& caseDir, const std::vector<TimeDir>& times, FunctionObjectList& list,
                     const Box& box, const vector& gravity, const std::vector<scalar>& density,
                     const CohesionEvaluator* cohesion);

} // namespace packFoam
