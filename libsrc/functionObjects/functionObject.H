// The base of the run-time function objects (doc/functionObjects.md): sampling control,
// the series file postProcessing/<name>/<startTime>/<name>.dat (or <name>.csv with
// `format csv;`: one plain header row, comma-separated), the restart state; and the
// state a sample reads. A function object only observes: it reads the particle state and
// the solver's result types (contactStatistics.H, cohesionField.H), never a kernel.
#pragma once

#include "box.H"
#include "cohesionField.H"
#include "contactStatistics.H"
#include "neighbourList.H"
#include "particleCloud.H"
#include "seriesFile.H"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace packFoam
{

class Dictionary;

// Evaluates the cohesion field of a state (field.force, field.magnitude). The solver hands
// one in after the fact (`packFoam -postProcess`), built on its cohesion pass; an observer
// calls it and never includes the pass.
using CohesionEvaluator = std::function<void(const ParticleCloud&, const Box&, const vector& gravity, CohesionField&)>;

// What the solver offers a function object at a sample (pointers may be null: e.g. no
// cohesion, or after the fact where no solver statistics exist).
struct FunctionObjectState
{
    const ParticleCloud* cloud = nullptr;
    const Box* box = nullptr;
    vector gravity = vector::Zero();
    const NeighbourList* contactList = nullptr;      // null: the object builds its own
    const ContactStatistics* contactStatistics = nullptr;
    const CohesionField* cohesion = nullptr;         // null: no cohesion (zeta 0) or evaluate below
    const CohesionEvaluator* evaluateCohesion = nullptr; // after the fact: the case's cohesion, if any
    std::vector<std::string> speciesNames;
};

class FunctionObject
{
public:
    // The series file's format: `dat` (tab-separated, `#` header lines naming the object,
    // its settings and the columns) or `csv` (comma-separated, one header row of the column
    // names, for pandas and spreadsheets).
    enum class Format { dat, csv };
    static const std::vector<std::string>& formatNames(); // {"dat", "csv"}

    // Reads writeControl, writeInterval and format (default: dat, or the list's default).
    FunctionObject(std::string name, const Dictionary& dict);
    virtual ~FunctionObject() = default;

    const std::string& name() const { return name_; }
    virtual std::string type() const = 0; // the typeName of its class

    // Whether a sample falls on this step (after the step to timeIndex, time t, step dt).
    bool due(label timeIndex, scalar t, scalar dt);
    // Open postProcessing/<name>/<startTimeName>/<name>.dat (.csv) and write the header.
    // (fileStem replaces <name> in the file name, e.g. for after-the-fact output.)
    void open(const std::filesystem::path& caseDir, const std::string& startTimeName, const FunctionObjectState& s,
              const std::string& fileStem = "");
    // Compute and append one row at time t.
    void write(scalar t, const FunctionObjectState& s);
    const std::filesystem::path& file() const { return file_; }
    Format format() const { return format_; }
    // The `functions`-level default, for an entry that names no format itself.
    void setDefaultFormat(Format f)
    {
        if (!formatGiven_) format_ = f;
    }

    // For tests and post-processing: the values of one sample.
    virtual std::vector<scalar> values(const FunctionObjectState& s) = 0;
    virtual std::vector<std::string> columns(const FunctionObjectState& s) const = 0; // "phi [-]"
    virtual std::string description() const = 0;
    // Whether the object asks the run to stop (settleControl); why, for the log.
    virtual bool stopRequested() const { return false; }
    virtual std::string stopMessage() const { return ""; }

    // State a restart needs to continue as the uninterrupted run (the sampling slot, a
    // stop rule's window), in <time>/uniform/functionObjects/functionObjectProperties.
    virtual void writeState(Dictionary& d) const;
    virtual void readState(const Dictionary& d);

protected:
    std::string name_;
    scalar sampleTime_ = 0; // t of the sample being computed (set by write)
    bool byTime_ = false;
    label stepInterval_ = 1;
    scalar timeInterval_ = 0;
    label lastSlot_ = -1;
    Format format_ = Format::dat;
    bool formatGiven_ = false;
    std::filesystem::path file_;
    SeriesFile series_;
};

} // namespace packFoam
