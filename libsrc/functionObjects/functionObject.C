#include "functionObject.H"
#include "dictionary.H"
#include "error.H"

#include <cmath>
#include <cstdio>

namespace packFoam
{

FunctionObject::FunctionObject(std::string name, const Dictionary& d) : name_(std::move(name))
{
    const std::string wc = d.getWordOrDefault("writeControl", {"timeStep", "runTime"}, "timeStep");
    byTime_ = wc == "runTime";
    if (byTime_)
    {
        timeInterval_ = d.getDimensioned<scalar>("writeInterval", dimTime);
        if (!(timeInterval_ > 0)) d.fail("writeInterval", "writeInterval (simulated time between samples) must be > 0");
    }
    else
    {
        stepInterval_ = d.getOrDefault<label>("writeInterval", 1);
        if (stepInterval_ < 1) d.fail("writeInterval", "writeInterval (steps between samples) must be >= 1");
    }
}

bool FunctionObject::due(label timeIndex, scalar t, scalar dt)
{
    if (!byTime_) return timeIndex % stepInterval_ == 0;
    const label slot = label(std::floor((t + 0.5 * dt) / timeInterval_));
    if (slot <= lastSlot_) return false;
    lastSlot_ = slot;
    return true;
}

void FunctionObject::open(const std::filesystem::path& caseDir, const std::string& startTimeName,
                          const FunctionObjectState& s, const std::string& fileStem)
{
    const std::filesystem::path dir = caseDir / "postProcessing" / name_ / startTimeName;
    std::filesystem::create_directories(dir);
    file_ = dir / ((fileStem.empty() ? name_ : fileStem) + ".dat");
    series_.open(file_);
    std::string header = "# " + type() + " '" + name_ + "': " + description() + "\n";
    char every[64];
    if (byTime_) std::snprintf(every, sizeof every, "%g s of simulated time", timeInterval_);
    else std::snprintf(every, sizeof every, "%ld step(s)", long(stepInterval_));
    header += std::string("# sampled every ") + every + "\n# Time [s]";
    for (const auto& c : columns(s)) header += "\t" + c;
    series_.append(header + "\n");
}

void FunctionObject::write(scalar t, const FunctionObjectState& s)
{
    sampleTime_ = t;
    const std::vector<scalar> v = values(s);
    char b[64];
    std::snprintf(b, sizeof b, "%.12g", t);
    std::string line = b;
    for (scalar x : v)
    {
        std::snprintf(b, sizeof b, "\t%.10g", x);
        line += b;
    }
    // One whole line per write(2), checked: a full disk stops the run, no half line stays.
    series_.append(line + "\n");
}

void FunctionObject::writeState(Dictionary& d) const { d.set("lastSlot", lastSlot_); }

void FunctionObject::readState(const Dictionary& d) { lastSlot_ = d.getOrDefault<label>("lastSlot", lastSlot_); }

} // namespace packFoam
