#include "stateIO.H"

#include "error.H"
#include "messageStream.H"

namespace packFoam
{

namespace fs = std::filesystem;

SolverState readSolverState(const fs::path& timeDir, const std::string& cloudName, bool forRestart)
{
    const auto dir = lagrangianDir(timeDir, cloudName);
    const fs::path props = cloudPropertiesFile(timeDir, cloudName);
    std::error_code ec;
    if (fs::exists(dir / "positions", ec) && !fs::exists(props, ec))
        throw FatalIOError("the cloud's cloudProperties is missing: packFoam needs its speciesNames to give each "
                           "typeId its material (initPack writes it; restore it or rerun initPack)",
                           props.string(), 0);

    SolverState s;
    s.cloud = readLagrangianCloud(timeDir, cloudName);
    const long long n = (long long)s.cloud.size();

    // A time directory packFoam wrote (it has force or torque) is a restart: every part of
    // the state must be there, or the run would silently continue from another state (at
    // rest, without its contacts' springs, at time index 0).
    const bool restart = fs::exists(dir / "force", ec) || fs::exists(dir / "torque", ec);
    const fs::path uniformTime = timeDir / "uniform" / "time";
    if (restart && forRestart)
    {
        std::vector<fs::path> required{dir / "U", dir / "omega", dir / "force", dir / "torque",
                                       contactHistoryFile(timeDir, cloudName), uniformTime};
        for (const fs::path& f : required)
            if (!fs::exists(f, ec))
                throw FatalIOError(f.filename().string() + " is missing from a restart time directory (written by "
                                       "packFoam: it has force/torque): continuing without it would start from a "
                                       "different state. Restore it, or restart from an earlier time directory.",
                                   f.string(), 0);
    }
    else if (forRestart)
    {
        // An initial state (initPack or hand-made): missing velocities have a safe meaning.
        for (const char* f : {"U", "omega"})
            if (!fs::exists(dir / f, ec))
                warning(std::string("no ") + f + " in " + dir.string() + ": every particle starts with zero "
                        + (f[0] == 'U' ? "velocity" : "spin"));
    }
    if (restart && fs::exists(dir / "force", ec) && fs::exists(dir / "torque", ec))
    {
        s.cloud.force() = readVectorField(dir / "force", n);
        s.cloud.torque() = readVectorField(dir / "torque", n);
        s.forcesKnown = true;
    }
    const fs::path historyFile = contactHistoryFile(timeDir, cloudName);
    if (fs::exists(historyFile, ec)) s.history = readContactHistory(historyFile);
    return s;
}

void writeSolverState(const std::filesystem::path& dir, const std::string& timeName, const ParticleCloud& cloud,
                      const ContactHistory& history, WriteFormat format,
                      const std::vector<std::pair<std::string, const std::vector<scalar>*>>& extraScalars)
{
    LagrangianWriteOptions o;
    o.format = format;
    o.precision = 17;
    o.timeName = timeName;
    writeLagrangianCloud(dir, cloud, o);
    writeLagrangianField(dir, cloud.name(), "force", cloud.force(), o);
    writeLagrangianField(dir, cloud.name(), "torque", cloud.torque(), o);
    for (const auto& [name, values] : extraScalars) writeLagrangianField(dir, cloud.name(), name, *values, o);
    writeContactHistory(contactHistoryFile(dir, cloud.name()), history, format,
                        timeName + "/lagrangian/" + cloud.name());
}

} // namespace packFoam
