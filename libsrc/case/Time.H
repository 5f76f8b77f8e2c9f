// Time: the run's clock, read from <case>/system/controlDict, and its time directories.
//
// controlDict keys (times in seconds; a unit annotation such as `2 [ms]` is converted):
//   startFrom       firstTime | startTime | latestTime           (default latestTime)
//   startTime       used by startFrom startTime                  (default 0)
//   endTime         required
//   deltaT          the step, s (with adjustTimeStep yes: the initial one, for OpenFOAM's tools)
//   adjustTimeStep  yes: the solver supplies the step with setDeltaT() (its time-step advisor);
//                   no (default): deltaT is the step. The old `deltaT auto;` means yes (warned:
//                   OpenFOAM's tools cannot read it)
//   writeControl    timeStep | runTime | adjustableRunTime | clockTime  (default timeStep)
//   writeInterval   steps (timeStep), simulated s (runTime, adjustableRunTime), wall s
//   purgeWrite      keep only the last N time directories written by this run (0: all)
//   writeFormat     ascii | binary                                (default ascii)
//   writePrecision  significant digits of written values          (default 6)
//   timeFormat      general | fixed | scientific                  (default general)
//   timePrecision   digits of time names, raised when needed      (default 6)
//   stopAt          endTime | writeNow | noWriteNow | nextWrite   (default endTime), as
//                   OpenFOAM: writeNow writes the current step and ends; noWriteNow ends
//                   without writing; nextWrite ends at the next write time
//   runTimeModifiable  yes (default): readModifiedControlDict() re-reads stopAt, endTime and
//                   writeInterval when the file changes during a run
// Keys read elsewhere (application, functions, timeStepCheck, libs, and OpenFOAM keys
// packFoam ignores: writeCompression, graphFormat, maxCo, maxDeltaT) are not reported; any
// other unread key is (warnUnread). The `functions` entries keep their read flags, for the
// function objects' own warnUnread().
//
// The loop, as in OpenFOAM:
//   Time runTime(args);
//   if (runTime.deltaTIsAuto()) runTime.setDeltaT(advisor.stableTimeStep());
//   while (runTime.loop())               // advances; deltaT() is the step just taken
//   {
//       printTimeLine(runTime);          // "Time = 0.001"
//       ... integrate over deltaT() ...
//       if (runTime.writeTime()) runTime.writeTimeDir([&](const fs::path& d) { ... });
//       printExecutionTime(runTime);     // "ExecutionTime = 0.5 s  ClockTime = 1 s"
//   }
//   printEnd();                          // "End"
//
// Write times: timeStep every writeInterval steps (of the absolute time index);
// runTime when t passes a multiple of writeInterval (the step nearest to it, t + dt/2);
// adjustableRunTime shortens steps (never lengthens them) so that t lands exactly on each
// multiple of writeInterval and on endTime; clockTime every writeInterval seconds of wall
// clock. Multiples are of absolute time (t = 0 origin), so a restart keeps the grid.
// The last step of a run (t reaching endTime) is always a write time, so every run ends
// restartable.
#pragma once

#include "TimeDirWriter.H"
#include "dictionary.H"
#include "primitives.H"
#include "timeNames.H"

#include <chrono>
#include <ctime>
#include <deque>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace packFoam
{

class argList;

struct TimeOptions
{
    bool dryRun = false;
    bool functionObjects = true;
    // controlDict keys the application reads itself later (no unread warning for them).
    std::vector<std::string> keysReadElsewhere;
    // Remove stale staging directories of killed runs (TimeDirWriter::cleanStale).
    bool cleanStale = true;
    // fsync written time directories before renaming them into place.
    bool sync = true;
};

class Time
{
public:
    enum class StartFrom { firstTime, startTime, latestTime };
    enum class WriteControl { timeStep, runTime, adjustableRunTime, clockTime };
    enum class WriteFormat { ascii, binary };
    enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };

    // Reads args.caseDir()/system/controlDict; -dry-run and -noFunctionObjects from args.
    explicit Time(const argList& args, const std::vector<std::string>& keysReadElsewhere = {});
    explicit Time(const std::filesystem::path& caseDir, const TimeOptions& options = TimeOptions());

    // The keys marked read on the application's behalf (see above).
    static const std::vector<std::string>& defaultKeysReadElsewhere();

    // -- Case ------------------------------------------------------------------------------

    const std::filesystem::path& caseDir() const { return caseDir_; }
    std::filesystem::path systemDir() const { return caseDir_ / "system"; }
    std::filesystem::path constantDir() const { return caseDir_ / "constant"; }
    // <case>/<timeName()>: where the current time's directory is (once written).
    std::filesystem::path timePath() const { return caseDir_ / timeName(); }
    // The directory the run starts from (may not exist, e.g. before initPack).
    std::filesystem::path startTimePath() const { return caseDir_ / startTimeName_; }
    const std::string& startTimeName() const { return startTimeName_; }

    const Dictionary& controlDict() const { return controlDict_; }
    bool dryRun() const { return dryRun_; }
    bool functionObjectsEnabled() const { return functionObjects_; }

    // -- Controls --------------------------------------------------------------------------

    StartFrom startFrom() const { return startFrom_; }
    scalar startTime() const { return startTime_; } // the resolved start value, s
    scalar endTime() const { return endTime_; }
    void setEndTime(scalar t) { endTime_ = t; }
    // Whether the solver supplies the step (setDeltaT): `adjustTimeStep yes;`, or the old
    // `deltaT auto;` (accepted with a warning: OpenFOAM's tools cannot read it).
    bool deltaTIsAuto() const { return deltaTIsAuto_; }
    // The step just taken after an increment; before the first one, the one set (0 when
    // `auto` and not set yet).
    scalar deltaT() const { return started_ ? deltaTStep_ : deltaTTarget_; }
    // The step for the following increments (adjustableRunTime may shorten one). s, > 0.
    void setDeltaT(scalar deltaT);
    WriteControl writeControl() const { return writeControl_; }
    scalar writeInterval() const { return writeInterval_; }
    label purgeWrite() const { return purgeWrite_; }
    WriteFormat writeFormat() const { return writeFormat_; }
    int writePrecision() const { return writePrecision_; }
    int timePrecision() const { return timePrecision_; }
    TimeFormat timeFormat() const { return timeFormat_; }
    StopAt stopAt() const { return stopAt_; }
    bool runTimeModifiable() const { return runTimeModifiable_; }

    // runTimeModifiable (OpenFOAM's): if system/controlDict changed since it was read (its
    // modification time, size or inode: one stat), re-read stopAt, endTime and writeInterval
    // and apply them from the current step (stopAt writeNow: this step is written and the run
    // ends; an endTime at or before the current time ends the run here, written). An edited
    // file that does not read (a syntax error, a bad value) is reported as a warning and the
    // settings stay as they were: a typo never kills a run. Other keys are not re-read
    // (writeControl, deltaT, solver, functions: a restart applies them; the log says so).
    // Returns whether a setting changed; each change is named in the log.
    bool readModifiedControlDict();

    // -- State -----------------------------------------------------------------------------

    scalar value() const { return value_; }
    label timeIndex() const { return timeIndex_; }
    // Name of the current time; raises timePrecision first if the name would not read
    // back as the current time (message on Info).
    std::string timeName() const;
    // Name of any time at the current precision (no raising).
    std::string timeName(scalar t) const { return packFoam::timeName(t, timePrecision_, timeFormat_); }

    // Set the current time (and index), e.g. initPack writing time 0 of a case that has
    // later times already. Name and write bookkeeping follow from it.
    void setTime(scalar t, label index = 0);

    // Whether another step is to be taken: t < endTime - dt/2.
    bool run() const;
    // If run(): advance (operator++) and return true; else false.
    bool loop();
    // Advance by one step; sets writeTime(). FatalError if deltaT is auto and not set.
    Time& operator++();
    bool writeTime() const { return writeTime_; }
    // OpenFOAM's writeAndEnd: the current time is written and the run ends after this step
    // (endTime becomes the current time).
    void writeAndEnd()
    {
        writeTime_ = true;
        endTime_ = value_;
    }
    // Whether the last increment reached the end of the run.
    bool isEnd() const { return started_ && !run(); }

    // -- Writing ---------------------------------------------------------------------------

    // A staging directory for the current time (see TimeDirWriter); honours dry run.
    TimeDirWriter timeDirWriter(bool overwrite = true) const;
    // Stage the current time's directory, let `writeFiles` fill it, add uniform/time
    // (value, name, index, deltaT), commit atomically, then purge (purgeWrite).
    void writeTimeDir(const std::function<void(const std::filesystem::path& dir)>& writeFiles,
                      bool overwrite = true);
    // Time directories written by this run, oldest first (after purging).
    const std::deque<std::string>& writtenTimes() const { return written_; }

    // -- Clocks ----------------------------------------------------------------------------

    // CPU seconds of this process, and wall seconds since construction.
    double elapsedCpuTime() const;
    double elapsedClockTime() const;
    // Replace the wall clock used by writeControl clockTime (seconds since construction).
    void setClock(std::function<double()> clock) { clock_ = std::move(clock); }

private:
    void readControlDict(const std::vector<std::string>& keysReadElsewhere);
    // The controlDict's stat signature (mtime ns, size, inode), for readModifiedControlDict.
    struct FileStamp
    {
        long long mtime = 0, size = -1, inode = 0;
        bool operator==(const FileStamp& o) const { return mtime == o.mtime && size == o.size && inode == o.inode; }
    };
    FileStamp controlDictStamp() const;
    // stopAt's effect on the step just taken (called by operator++ and after a re-read).
    void applyStopAt();
    void resolveStart();
    void advanceValue(scalar dt);
    label runTimeWriteIndex(scalar t, scalar dt) const;
    void purge();

    std::filesystem::path caseDir_;
    Dictionary controlDict_;
    bool dryRun_ = false;
    bool functionObjects_ = true;
    bool sync_ = true;

    StartFrom startFrom_ = StartFrom::latestTime;
    scalar startTimeKey_ = 0;
    scalar startTime_ = 0;
    std::string startTimeName_ = "0";
    scalar endTime_ = 0;
    bool deltaTIsAuto_ = false;
    scalar deltaTTarget_ = 0;
    scalar deltaTStep_ = 0;
    WriteControl writeControl_ = WriteControl::timeStep;
    scalar writeInterval_ = 1;
    label purgeWrite_ = 0;
    WriteFormat writeFormat_ = WriteFormat::ascii;
    int writePrecision_ = 6;
    mutable int timePrecision_ = 6;
    TimeFormat timeFormat_ = TimeFormat::general;
    StopAt stopAt_ = StopAt::endTime;
    bool runTimeModifiable_ = true;
    FileStamp controlDictStamp_;
    bool stopAnnounced_ = false;

    scalar value_ = 0;
    scalar compensation_ = 0; // Kahan summation: t stays exact to rounding over 1e9 steps
    label timeIndex_ = 0;
    bool started_ = false;
    bool writeTime_ = false;
    label writeIndex_ = 0;
    mutable label namedIndex_ = -1;
    mutable std::string name_;

    std::deque<std::string> written_;
    std::function<double()> clock_;
    std::chrono::steady_clock::time_point wallStart_;
    std::clock_t cpuStart_ = 0;
};

// -- Log lines that OpenFOAM's tools (foamLog, PyFoam) parse ------------------------------

// "Time = <name>" followed by a blank line, as OpenFOAM's solvers print it.
void printTimeLine(const Time& runTime, std::ostream& os);
void printTimeLine(const Time& runTime);
// "ExecutionTime = <cpu s> s  ClockTime = <wall s, integer> s" and a blank line.
void printExecutionTime(const Time& runTime, std::ostream& os);
void printExecutionTime(const Time& runTime);
// "End".
void printEnd(std::ostream& os);
void printEnd();

} // namespace packFoam
