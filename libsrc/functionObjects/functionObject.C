#include "functionObject.H"
#include "dictionary.H"
#include "error.H"

#include <cmath>
#include <cstdio>

namespace packFoam
{

const std::vector<std::string>& FunctionObject::formatNames()
{
    static const std::vector<std::string> names{"dat", "csv"};
    return names;
}

namespace
{

// A CSV field: quoted (quotes doubled) only if it holds a comma, a quote or a newline, as
// RFC 4180 readers expect.
std::string csvField(const std::string& s)
{
    const bool quote = s.find_first_of(",\"\n") != std::string::npos;
    if (!quote) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

} // namespace

FunctionObject::FunctionObject(std::string name, const Dictionary& d) : name_(std::move(name))
{
    formatGiven_ = d.found("format");
    if (formatGiven_) format_ = d.getWord("format", formatNames()) == "csv" ? Format::csv : Format::dat;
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
    const bool csv = format_ == Format::csv;
    file_ = dir / ((fileStem.empty() ? name_ : fileStem) + (csv ? ".csv" : ".dat"));
    series_.open(file_);
    if (csv)
    {
        // One plain header row: what pandas.read_csv and a spreadsheet take as column names.
        std::string header = csvField("Time [s]");
        for (const auto& c : columns(s)) header += "," + csvField(c);
        series_.append(header + "\n");
        return;
    }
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
    const char* separated = format_ == Format::csv ? ",%.10g" : "\t%.10g";
    for (scalar x : v)
    {
        std::snprintf(b, sizeof b, separated, x);
        line += b;
    }
    // One whole line per write(2), checked: a full disk stops the run, no half line stays.
    series_.append(line + "\n");
}

void FunctionObject::writeState(Dictionary& d) const { d.set("lastSlot", lastSlot_); }

void FunctionObject::readState(const Dictionary& d) { lastSlot_ = d.getOrDefault<label>("lastSlot", lastSlot_); }

} // namespace packFoam
