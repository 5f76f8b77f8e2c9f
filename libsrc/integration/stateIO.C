#include "stateIO.H"

namespace packFoam
{

SolverState readSolverState(const std::filesystem::path& timeDir, const std::string& cloudName)
{
    SolverState s;
    s.cloud = readLagrangianCloud(timeDir, cloudName);
    const auto dir = lagrangianDir(timeDir, cloudName);
    const long long n = (long long)s.cloud.size();
    if (std::filesystem::exists(dir / "force") && std::filesystem::exists(dir / "torque"))
    {
        s.cloud.force() = readVectorField(dir / "force", n);
        s.cloud.torque() = readVectorField(dir / "torque", n);
        s.forcesKnown = true;
    }
    const auto h = contactHistoryFile(timeDir, cloudName);
    if (std::filesystem::exists(h)) s.history = readContactHistory(h);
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
