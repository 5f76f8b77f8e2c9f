// A time directory's full solver state: the lagrangian cloud (OpenFOAM layout), the
// forces and torques of the last evaluation (`force`, `torque`: velocity Verlet's first
// half-kick of the next step needs them) and the contact history. Together they make a
// restart bitwise identical to an uninterrupted run; for ascii, velocities, forces and
// history are written with 17 significant digits (exact round trip) whatever
// writePrecision says.
#pragma once

#include "contactHistory.H"
#include "lagrangianIO.H"
#include "particleCloud.H"

#include <filesystem>
#include <optional>

namespace packFoam
{

struct SolverState
{
    ParticleCloud cloud;
    bool forcesKnown = false; // force and torque read from the directory
    ContactHistory history;
};

// forRestart: a directory packFoam wrote (it has force/torque) must hold the whole state (U,
// omega, contactHistory, uniform/time), or FatalIOError naming the missing file; an initial
// state without U or omega warns. Readers that only look at the state (-postProcess) pass
// false: what is there is read, nothing is required beyond positions and d.
SolverState readSolverState(const std::filesystem::path& timeDir, const std::string& cloudName = "particles",
                            bool forRestart = true);

void writeSolverState(const std::filesystem::path& dir, const std::string& timeName, const ParticleCloud& cloud,
                      const ContactHistory& history, WriteFormat format,
                      const std::vector<std::pair<std::string, const std::vector<scalar>*>>& extraScalars = {});

} // namespace packFoam
