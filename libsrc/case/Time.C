#include "Time.H"

#include "argList.H"
#include "error.H"
#include "messageStream.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace packFoam
{

namespace fs = std::filesystem;

namespace
{

TimeOptions optionsFrom(const argList& args, const std::vector<std::string>& keys)
{
    TimeOptions o;
    o.dryRun = args.dryRun();
    o.functionObjects = args.functionObjectsEnabled();
    o.keysReadElsewhere = keys;
    return o;
}

const std::vector<std::string> stopAtNames{"endTime", "writeNow", "noWriteNow", "nextWrite"};

Time::StopAt stopAtOf(const std::string& w)
{
    return w == "writeNow"   ? Time::StopAt::writeNow
        : w == "noWriteNow"  ? Time::StopAt::noWriteNow
        : w == "nextWrite"   ? Time::StopAt::nextWrite
                             : Time::StopAt::endTime;
}

std::string nameOf(Time::StopAt s) { return stopAtNames[std::size_t(s)]; }

// writeInterval of controlDict `d` for write control `wc` (checked as at start-up).
scalar readWriteInterval(const Dictionary& d, Time::WriteControl wc)
{
    if (wc == Time::WriteControl::timeStep)
    {
        const scalar w = d.get<scalar>("writeInterval");
        if (!(w >= 1) || w != std::floor(w))
            d.fail("writeInterval", "writeControl timeStep needs a whole number of steps >= 1");
        return w;
    }
    const scalar w = d.getDimensioned<scalar>("writeInterval", dimTime);
    if (!(w > 0)) d.fail("writeInterval", "expected a positive interval in s");
    return w;
}

} // namespace

const std::vector<std::string>& Time::defaultKeysReadElsewhere()
{
    static const std::vector<std::string> keys{
        "application", "functions", "timeStepCheck", "libs",
        // OpenFOAM keys that mean nothing to packFoam: accepted and ignored.
        "writeCompression", "graphFormat", "maxCo", "maxDeltaT"};
    return keys;
}

Time::Time(const argList& args, const std::vector<std::string>& keysReadElsewhere)
: Time(args.caseDir(), optionsFrom(args, keysReadElsewhere))
{}

Time::Time(const fs::path& caseDir, const TimeOptions& options)
: caseDir_(caseDir), dryRun_(options.dryRun), functionObjects_(options.functionObjects),
  sync_(options.sync), wallStart_(std::chrono::steady_clock::now()), cpuStart_(std::clock())
{
    Info() << "Create time\n" << std::endl;
    const fs::path file = systemDir() / "controlDict";
    std::error_code ec;
    if (!fs::exists(file, ec))
        throw FatalError("cannot find " + file.string() + ": is " + caseDir_.string()
                         + " a case directory? (use -case DIR)");
    controlDictStamp_ = controlDictStamp();
    controlDict_ = Dictionary::readFile(file);
    readControlDict(options.keysReadElsewhere);
    if (options.cleanStale) TimeDirWriter::cleanStale(caseDir_, dryRun_);
    resolveStart();
}

void Time::readControlDict(const std::vector<std::string>& keysReadElsewhere)
{
    const Dictionary& d = controlDict_;

    const std::string from =
        d.getWordOrDefault("startFrom", {"firstTime", "startTime", "latestTime"}, "latestTime");
    startFrom_ = from == "firstTime" ? StartFrom::firstTime
        : from == "startTime"        ? StartFrom::startTime
                                     : StartFrom::latestTime;
    startTimeKey_ = d.getDimensionedOrDefault<scalar>("startTime", dimTime, 0.0);
    endTime_ = d.getDimensioned<scalar>("endTime", dimTime);

    // The time step. `adjustTimeStep yes;` (OpenFOAM's own key): the solver's time-step advisor
    // supplies it (setDeltaT) and deltaT is only the initial value OpenFOAM's tools read.
    // `adjustTimeStep no;` (the default): deltaT is the step. The old `deltaT auto;` means
    // `adjustTimeStep yes;` but no OpenFOAM tool reads it: accepted with a warning.
    const bool adjustGiven = d.found("adjustTimeStep");
    const bool adjust = d.getOrDefault<bool>("adjustTimeStep", false);
    const Entry& dt = d.lookupEntry("deltaT");
    if (!dt.isDict() && dt.tokens.size() == 1 && dt.tokens[0].isWord() && dt.tokens[0].text == "auto")
    {
        if (adjustGiven && !adjust)
            d.fail("deltaT", "'deltaT auto' contradicts 'adjustTimeStep no': write 'adjustTimeStep yes;' and a"
                             " number for deltaT (the initial step), or give the step itself");
        warning("deltaT auto in " + dt.file + " at line " + std::to_string(dt.line)
                + ": OpenFOAM's tools (foamListTimes, foamToVTK, ParaView's reader) cannot read it"
                  " (\"expected scalar value, found word 'auto'\"). Write 'adjustTimeStep yes;' and"
                  " 'deltaT <initial step in s>;': packFoam then uses the time-step advisor's step, as"
                  " with deltaT auto.");
        deltaTIsAuto_ = true;
        deltaTTarget_ = 0;
    }
    else
    {
        const scalar given = d.getDimensioned<scalar>("deltaT", dimTime);
        if (!(given > 0))
            d.fail("deltaT", adjust ? "expected a positive initial time step (adjustTimeStep yes: the time-step"
                                      " advisor supplies the step; OpenFOAM's tools read this one)"
                                    : "expected a positive time step (or 'adjustTimeStep yes;' to take the"
                                      " time-step advisor's)");
        // adjustTimeStep yes: as deltaT auto, the advisor's step, set before the first one.
        deltaTIsAuto_ = adjust;
        deltaTTarget_ = adjust ? 0 : given;
    }

    const std::string wc = d.getWordOrDefault(
        "writeControl", {"timeStep", "runTime", "adjustableRunTime", "clockTime"}, "timeStep");
    writeControl_ = wc == "timeStep"    ? WriteControl::timeStep
        : wc == "runTime"               ? WriteControl::runTime
        : wc == "adjustableRunTime"     ? WriteControl::adjustableRunTime
                                        : WriteControl::clockTime;
    writeInterval_ = readWriteInterval(d, writeControl_);

    purgeWrite_ = d.getOrDefault<label>("purgeWrite", 0);
    if (purgeWrite_ < 0) d.fail("purgeWrite", "expected 0 (keep all) or a positive count");

    writeFormat_ = d.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii") == "binary"
        ? WriteFormat::binary
        : WriteFormat::ascii;
    writePrecision_ = d.getOrDefault<int>("writePrecision", 6);
    if (writePrecision_ < 1 || writePrecision_ > 17) d.fail("writePrecision", "expected 1 to 17 digits");
    const std::string tf =
        d.getWordOrDefault("timeFormat", {"general", "fixed", "scientific"}, "general");
    timeFormat_ = tf == "fixed" ? TimeFormat::fixed
        : tf == "scientific"    ? TimeFormat::scientific
                                : TimeFormat::general;
    timePrecision_ = d.getOrDefault<int>("timePrecision", 6);
    if (timePrecision_ < 1 || timePrecision_ > maxTimePrecision)
        d.fail("timePrecision", "expected 1 to 17 digits");
    stopAt_ = stopAtOf(d.getWordOrDefault("stopAt", stopAtNames, "endTime"));
    runTimeModifiable_ = d.getOrDefault<bool>("runTimeModifiable", true);

    // Keys other parts of the application read: not typos.
    std::vector<std::string> later = defaultKeysReadElsewhere();
    later.insert(later.end(), keysReadElsewhere.begin(), keysReadElsewhere.end());
    // Sub-dictionaries among them (functions { ... }) are hidden from this check only:
    // their read flags are restored afterwards, so their owners (function objects) can
    // call warnUnread() on them and catch their own typos.
    std::vector<std::pair<const Entry*, bool>> saved;
    std::function<void(const Dictionary&)> save = [&](const Dictionary& sub) {
        for (const auto& e : sub.entries())
        {
            saved.emplace_back(e.get(), e->read);
            if (e->isDict()) save(*e->dict);
        }
    };
    for (const std::string& k : later)
    {
        if (!d.found(k)) continue;
        const Entry* e = d.findEntry(k);
        e->read = true;
        if (e->isDict())
        {
            save(*e->dict);
            e->dict->markRead();
        }
    }
    d.warnUnread();
    for (const auto& [e, wasRead] : saved) e->read = wasRead;
}

void Time::resolveStart()
{
    const std::vector<TimeDir> times = timeDirectories(caseDir_);
    TimeDir start{"", startTimeKey_};
    if (startFrom_ == StartFrom::latestTime && !times.empty()) start = times.back();
    else if (startFrom_ == StartFrom::firstTime && !times.empty()) start = times.front();
    else
    {
        // startTime (or no time directory yet): the directory of that value, if any.
        for (const TimeDir& t : times)
            if (std::abs(t.value - startTimeKey_) <= 1e-12 * std::max(std::abs(t.value), 1e-300))
                start = t;
    }
    startTime_ = start.value;
    value_ = startTime_;
    if (start.name.empty())
    {
        startTimeName_ = timeName(startTime_);
    }
    else
    {
        startTimeName_ = start.name;
        // Enough digits for the name we start from to be spelled the same.
        int p = timePrecision_;
        while (p < maxTimePrecision && packFoam::timeName(startTime_, p, timeFormat_) != start.name) ++p;
        if (packFoam::timeName(startTime_, p, timeFormat_) == start.name && p != timePrecision_)
        {
            Info() << "Increased the timePrecision from " << timePrecision_ << " to " << p
                   << " to name the start time " << start.name << std::endl;
            timePrecision_ = p;
        }
    }

    // Continue a restart exactly (OpenFOAM's <time>/uniform/time): the time value to the
    // last bit (the directory name is rounded to timePrecision), the time index (re-sorts,
    // cohesion updates and timeStep writes count from t = 0), the time precision the run had
    // raised to (later names are spelled as in the uninterrupted run) and the summation's
    // compensation term.
    const fs::path uniformTime = startTimePath() / "uniform" / "time";
    std::error_code ec;
    if (!start.name.empty() && fs::exists(uniformTime, ec))
    {
        const Dictionary u = Dictionary::readFile(uniformTime);
        timeIndex_ = u.getOrDefault<label>("index", 0);
        if (timeIndex_ < 0) u.fail("index", "the time index must be >= 0");
        if (u.found("value"))
        {
            const scalar v = u.get<scalar>("value");
            const scalar named = startTime_;
            const scalar rounding = 0.5 * std::pow(10.0, 1 - timePrecision_) * std::max(std::abs(named), std::abs(v));
            if (!std::isfinite(v) || std::abs(v - named) > 1.01 * rounding + 1e-300)
                u.fail("value", "the time value " + packFoam::timeName(v, 17, TimeFormat::general)
                                    + " does not match the directory's name " + start.name
                                    + " (a copied or renamed time directory? correct or remove uniform/time)");
            startTime_ = value_ = v;
        }
        const int precision = u.getOrDefault<int>("timePrecision", timePrecision_);
        if (precision > timePrecision_ && precision <= maxTimePrecision) timePrecision_ = precision;
        compensation_ = u.getOrDefault<scalar>("compensation", 0.0);
        if (!std::isfinite(compensation_)) u.fail("compensation", "must be finite");
    }
    Info() << "Starting time loop at t = " << startTimeName_ << " s (startFrom "
           << (startFrom_ == StartFrom::firstTime   ? "firstTime"
               : startFrom_ == StartFrom::startTime ? "startTime"
                                                    : "latestTime")
           << ")\n" << std::endl;
}

void Time::setTime(scalar t, label index)
{
    value_ = t;
    compensation_ = 0;
    timeIndex_ = index;
    namedIndex_ = -1;
    writeTime_ = false;
    started_ = false; // write bookkeeping restarts from here at the next increment
}

void Time::setDeltaT(scalar deltaT)
{
    if (!(deltaT > 0) || !std::isfinite(deltaT))
    {
        std::ostringstream os;
        os << "the time step must be positive and finite, not " << deltaT
           << (deltaTIsAuto_ ? " (adjustTimeStep yes: the time-step advisor derived it from the materials and radii of the "
                               "case; check Y, rho and d)"
                             : "");
        throw FatalError(os.str());
    }
    deltaTTarget_ = deltaT;
}

std::string Time::timeName() const
{
    if (namedIndex_ == timeIndex_ && started_) return name_;
    const scalar dt = deltaT() > 0 ? deltaT() : 0;
    const int p = requiredTimePrecision(value_, dt, timePrecision_, timeFormat_);
    if (p > timePrecision_)
    {
        Info() << "Increased the timePrecision from " << timePrecision_ << " to " << p
               << " to distinguish between timeNames at time "
               << packFoam::timeName(value_, p, timeFormat_) << std::endl;
        timePrecision_ = p;
    }
    name_ = packFoam::timeName(value_, timePrecision_, timeFormat_);
    namedIndex_ = started_ ? timeIndex_ : -1;
    return name_;
}

bool Time::run() const
{
    const scalar dt = started_ ? std::max(deltaTStep_, deltaTTarget_) : deltaTTarget_;
    const scalar tol = dt > 0 ? 0.5 * dt : 1e-12 * std::max(std::abs(endTime_), 1e-300);
    if (writeControl_ == WriteControl::adjustableRunTime)
    {
        // Steps land on endTime exactly; only rounding can leave a sliver.
        return value_ < endTime_ - 1e-9 * (dt > 0 ? dt : std::abs(endTime_));
    }
    return value_ < endTime_ - tol;
}

bool Time::loop()
{
    if (!run()) return false;
    ++*this;
    return true;
}

void Time::advanceValue(scalar dt)
{
    // Kahan summation: the accumulated time keeps its last bits over many tiny steps, so
    // time names at dt = 1e-9 s do not drift.
    const scalar y = dt - compensation_;
    const scalar t = value_ + y;
    compensation_ = (t - value_) - y;
    value_ = t;
}

label Time::runTimeWriteIndex(scalar t, scalar dt) const
{
    return label(std::floor((t + 0.5 * dt) / writeInterval_));
}

double Time::elapsedCpuTime() const { return double(std::clock() - cpuStart_) / CLOCKS_PER_SEC; }

double Time::elapsedClockTime() const
{
    if (clock_) return clock_();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
}

Time& Time::operator++()
{
    if (!(deltaTTarget_ > 0))
        throw FatalError(deltaTIsAuto_
                             ? "adjustTimeStep yes (or deltaT auto) in " + (systemDir() / "controlDict").string()
                                   + ": the solver must supply it (Time::setDeltaT) before the first step"
                             : "deltaT must be positive");
    if (!started_)
    {
        switch (writeControl_)
        {
        case WriteControl::runTime:
        case WriteControl::adjustableRunTime:
            writeIndex_ = runTimeWriteIndex(value_, deltaTTarget_);
            break;
        case WriteControl::clockTime: writeIndex_ = 0; break;
        case WriteControl::timeStep: break;
        }
        started_ = true;
    }

    scalar dt = deltaTTarget_;
    bool landExactly = false;
    scalar target = 0;
    if (writeControl_ == WriteControl::adjustableRunTime)
    {
        target = std::min(scalar(writeIndex_ + 1) * writeInterval_, endTime_);
        const scalar remaining = target - value_;
        if (remaining > 0)
        {
            // Spread the remaining interval evenly over whole steps, none longer than dt.
            const scalar steps = std::ceil(remaining / dt * (1 - 1e-9));
            const scalar n = std::max<scalar>(1, steps);
            dt = remaining / n;
            landExactly = n == 1;
        }
    }
    deltaTStep_ = dt;
    advanceValue(dt);
    if (landExactly)
    {
        value_ = target;
        compensation_ = 0;
    }
    if (std::abs(value_) < 1e-9 * dt) value_ = 0;
    ++timeIndex_;

    writeTime_ = false;
    switch (writeControl_)
    {
    case WriteControl::timeStep:
        writeTime_ = timeIndex_ % label(writeInterval_) == 0;
        break;
    case WriteControl::runTime:
    case WriteControl::adjustableRunTime:
    {
        const label idx = runTimeWriteIndex(value_, dt);
        if (idx > writeIndex_)
        {
            writeTime_ = true;
            writeIndex_ = idx;
        }
        break;
    }
    case WriteControl::clockTime:
    {
        const label idx = label(std::floor(elapsedClockTime() / writeInterval_));
        if (idx > writeIndex_)
        {
            writeTime_ = true;
            writeIndex_ = idx;
        }
        break;
    }
    }
    applyStopAt();
    // The end of every run is written (stopAt noWriteNow asks for the opposite).
    if (!run() && stopAt_ != StopAt::noWriteNow) writeTime_ = true;
    return *this;
}

void Time::applyStopAt()
{
    if (!started_) return;
    const scalar was = endTime_;
    switch (stopAt_)
    {
    case StopAt::endTime: return;
    case StopAt::writeNow: writeAndEnd(); break;
    case StopAt::noWriteNow: endTime_ = value_; break;
    case StopAt::nextWrite:
        if (!writeTime_) return;
        endTime_ = value_;
        break;
    }
    if (stopAnnounced_) return;
    stopAnnounced_ = true;
    const std::string name = timeName(); // may print a precision message first
    Info() << "stopAt " << nameOf(stopAt_) << " in " << (systemDir() / "controlDict").string() << ": the run ends at t = "
           << name << " s" << (stopAt_ == StopAt::noWriteNow && !writeTime_ ? ", not written" : ", written")
           << " (endTime was " << timeName(was) << " s)" << std::endl;
}

Time::FileStamp Time::controlDictStamp() const
{
    struct stat st{};
    FileStamp f;
    if (::stat((systemDir() / "controlDict").c_str(), &st) != 0) return f;
    f.mtime = (long long)st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
    f.size = (long long)st.st_size;
    f.inode = (long long)st.st_ino;
    return f;
}

bool Time::readModifiedControlDict()
{
    if (!runTimeModifiable_) return false;
    const FileStamp now = controlDictStamp();
    if (now == controlDictStamp_ || now.size < 0) return false; // unchanged, or gone (being replaced)
    controlDictStamp_ = now;
    const fs::path file = systemDir() / "controlDict";
    StopAt stopAt = stopAt_;
    scalar endTime = endTime_, writeInterval = writeInterval_;
    bool modifiable = true;
    std::string writeControl;
    try
    {
        const Dictionary d = Dictionary::readFile(file);
        stopAt = stopAtOf(d.getWordOrDefault("stopAt", stopAtNames, "endTime"));
        endTime = d.getDimensioned<scalar>("endTime", dimTime);
        if (!std::isfinite(endTime)) d.fail("endTime", "endTime must be a finite time in s");
        writeControl = d.getWordOrDefault(
            "writeControl", {"timeStep", "runTime", "adjustableRunTime", "clockTime"}, "timeStep");
        writeInterval = readWriteInterval(d, writeControl_);
        modifiable = d.getOrDefault<bool>("runTimeModifiable", true);
    }
    catch (const std::exception& e)
    {
        warning(file.string() + " was modified during the run but cannot be read; the run goes on with the settings "
                "it had (stopAt " + nameOf(stopAt_) + ", endTime " + timeName(endTime_) + " s). Correct the file and "
                "save it again.\n" + e.what());
        return false;
    }

    std::ostringstream changes;
    const std::string wasWriteControl = writeControl_ == WriteControl::timeStep ? "timeStep"
        : writeControl_ == WriteControl::runTime                                ? "runTime"
        : writeControl_ == WriteControl::adjustableRunTime                      ? "adjustableRunTime"
                                                                                : "clockTime";
    if (writeControl != wasWriteControl)
        changes << "\n    writeControl " << writeControl << " not applied during a run (stays " << wasWriteControl
                << "; a restart applies it)";
    bool changed = false;
    if (endTime != endTime_)
    {
        changes << "\n    endTime " << timeName(endTime) << " s (was " << timeName(endTime_) << " s)";
        endTime_ = endTime;
        changed = true;
    }
    if (writeInterval != writeInterval_)
    {
        changes << "\n    writeInterval " << writeInterval << " (was " << writeInterval_ << ")";
        writeInterval_ = writeInterval;
        // The next write is at the next multiple of the new interval.
        if (writeControl_ == WriteControl::runTime || writeControl_ == WriteControl::adjustableRunTime)
            writeIndex_ = runTimeWriteIndex(value_, started_ ? deltaTStep_ : deltaTTarget_);
        else if (writeControl_ == WriteControl::clockTime)
            writeIndex_ = label(std::floor(elapsedClockTime() / writeInterval_));
        changed = true;
    }
    if (stopAt != stopAt_)
    {
        changes << "\n    stopAt " << nameOf(stopAt) << " (was " << nameOf(stopAt_) << ")";
        stopAt_ = stopAt;
        stopAnnounced_ = false;
        changed = true;
    }
    if (!modifiable)
    {
        changes << "\n    runTimeModifiable no: the file is no longer re-read during this run";
        runTimeModifiable_ = false;
    }
    const std::string text = changes.str();
    Info() << file.string() << " modified at t = " << timeName(value_) << " s:"
           << (text.empty() ? std::string(" no setting packFoam re-reads changed (stopAt, endTime, writeInterval)") : text)
           << std::endl;
    if (!changed) return false;
    applyStopAt();
    // An endTime at or before the current time ends the run here, and the end is written.
    if (started_ && !run() && stopAt_ != StopAt::noWriteNow) writeTime_ = true;
    return true;
}

TimeDirWriter Time::timeDirWriter(bool overwrite) const
{
    TimeDirWriter w(caseDir_, timeName(), overwrite, dryRun_);
    w.setSync(sync_);
    return w;
}

void Time::writeTimeDir(const std::function<void(const fs::path& dir)>& writeFiles, bool overwrite)
{
    TimeDirWriter w = timeDirWriter(overwrite);
    if (writeFiles) writeFiles(w.path());

    Dictionary u("time");
    u.setTokens("value", toTokens(value_, 17));
    u.set("name", std::string(timeName()));
    u.set("index", timeIndex_);
    u.setTokens("deltaT", toTokens(deltaT(), 17));
    // packFoam's own: what a restart needs to continue exactly as the uninterrupted run.
    u.set("timePrecision", timePrecision_);
    u.setTokens("compensation", toTokens(compensation_, 17));
    fs::create_directories(w.path() / "uniform");
    u.writeFile(w.path() / "uniform" / "time", "dictionary", "time");

    w.commit();
    const std::string name = w.timeName();
    written_.erase(std::remove(written_.begin(), written_.end(), name), written_.end());
    written_.push_back(name);
    purge();
}

void Time::purge()
{
    if (purgeWrite_ <= 0) return;
    while (label(written_.size()) > purgeWrite_)
    {
        const fs::path old = caseDir_ / written_.front();
        written_.pop_front();
        if (dryRun_) continue;
        // Hide it first (one rename), so a kill during the removal leaves no partial
        // time directory, only a hidden one that the next start-up removes.
        const fs::path hidden =
            caseDir_ / ("." + old.filename().string() + ".purging-" + std::to_string(::getpid()));
        std::error_code ec;
        fs::rename(old, hidden, ec);
        fs::remove_all(ec ? old : hidden, ec);
    }
}

// -- Log lines --------------------------------------------------------------------------

void printTimeLine(const Time& runTime, std::ostream& os)
{
    const std::string name = runTime.timeName(); // may print a precision message first
    os << "Time = " << name << "\n" << std::endl;
}

void printTimeLine(const Time& runTime) { printTimeLine(runTime, Info()); }

void printExecutionTime(const Time& runTime, std::ostream& os)
{
    std::ostringstream cpu;
    cpu.precision(6);
    cpu << runTime.elapsedCpuTime();
    os << "ExecutionTime = " << cpu.str() << " s  ClockTime = "
       << label(std::floor(runTime.elapsedClockTime() + 0.5)) << " s\n" << std::endl;
}

void printExecutionTime(const Time& runTime) { printExecutionTime(runTime, Info()); }

void printEnd(std::ostream& os) { os << "End\n" << std::endl; }

void printEnd() { printEnd(Info()); }

} // namespace packFoam
