// The function objects of a run: controlDict's `functions` entries, sampled together.
#pragma once

#include "functionObject.H"

namespace packFoam
{

class FunctionObjectList
{
public:
    FunctionObjectList() = default;
    // The `functions` sub-dictionary of controlDict (absent: none); disabled entries skipped.
    // warnUnread() is called on each entry.
    explicit FunctionObjectList(const Dictionary* functions);

    bool empty() const { return objects_.empty(); }
    std::size_t size() const { return objects_.size(); }
    FunctionObject& operator[](std::size_t k) { return *objects_[k]; }

    // Opens the files and writes the start time's row.
    void start(const std::filesystem::path& caseDir, const std::string& startTimeName, scalar t0,
               const FunctionObjectState& s);
    // Whether any object samples at this step (cheap; the solver builds the state only then).
    bool due(label timeIndex, scalar t, scalar dt);
    // Writes the objects that are due (call after due() returned true).
    void execute(scalar t, const FunctionObjectState& s);
    // Whether some object asks the run to stop; its message.
    bool stopRequested() const;
    std::string stopMessage() const;

    // Each object's restart state into / out of <timeDir>/uniform/functionObjects/
    // functionObjectProperties (OpenFOAM's place for it). readState (before start()) reads
    // the state of the objects found there; a time directory without the file leaves them new.
    void writeState(const std::filesystem::path& timeDir) const;
    void readState(const std::filesystem::path& timeDir);

private:
    std::vector<std::unique_ptr<FunctionObject>> objects_;
    std::vector<char> due_;
};

} // namespace packFoam
