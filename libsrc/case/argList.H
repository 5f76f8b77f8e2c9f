// argList: the command line of a packFoam application, in OpenFOAM's style.
//
// Every application accepts the standard options
//   -case DIR            case directory (default: the current directory)
//   -dry-run             read and check everything, write nothing
//   -time RANGES         select times: 0.01 | 0:0.02 | :0.01 | 0.01: | comma-separated list
//   -latestTime          select the latest time only
//   -noZero              exclude time 0 from the selection
//   -noFunctionObjects   do not run the function objects of controlDict
//   -help                print the usage table and exit
// and registers its own with addBoolOption / addOption / addArgument before parse().
// An unknown option is a FatalError naming it and the nearest registered option.
// -parallel (OpenFOAM's MPI run) is a FatalError saying that there is no domain decomposition
// yet and what to use instead (solver { nThreads N; } in controlDict, packSweep for many cases).
// Times in option values are in seconds (SI), as everywhere in packFoam.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace packFoam
{

class argList
{
public:
    // `executable` is the application's name, `synopsis` one line saying what it does.
    explicit argList(std::string executable, std::string synopsis = "");

    // -- Registration (before parse) ------------------------------------------------------

    // A switch: `-name`.
    void addBoolOption(const std::string& name, const std::string& description);
    // An option with a value: `-name VALUE`; `argName` is shown in the usage table.
    void addOption(const std::string& name, const std::string& argName,
                   const std::string& description);
    // A required positional argument (in order), e.g. packDict's FILE.
    void addArgument(const std::string& argName, const std::string& description = "");
    // Remove a standard option the application has no use for (e.g. -time for initPack).
    void removeOption(const std::string& name);
    // Remove -time, -latestTime and -noZero together.
    void noTimeOptions();
    // A paragraph printed below the usage table.
    void addNote(const std::string& note);
    // Do not print the banner (tools whose stdout is data, such as packDict).
    void noBanner() { banner_ = false; }

    // -- Parsing --------------------------------------------------------------------------

    // FatalError for an unknown option (with the nearest one), a missing option value,
    // a wrong number of arguments, or a -case directory that does not exist.
    // -help only sets helpRequested(): argument counts are not checked then.
    void parse(int argc, const char* const argv[]);
    void parse(const std::vector<std::string>& args); // args without argv[0]

    bool helpRequested() const { return help_; }
    void printUsage(std::ostream& os) const;
    bool bannerEnabled() const { return banner_; }
    // The OpenFOAM-style banner: Build, Exec, Date, Time, Host, PID, Case, nProcs, threads.
    void printBanner(std::ostream& os) const;

    // -- Queries --------------------------------------------------------------------------

    const std::string& executable() const { return executable_; }
    // Absolute, normalised case directory.
    const std::filesystem::path& caseDir() const { return caseDir_; }
    bool dryRun() const { return found("dry-run"); }
    bool functionObjectsEnabled() const { return !found("noFunctionObjects"); }

    // Whether an option was given (name without the leading '-').
    bool found(const std::string& name) const;
    // The value of a value option; FatalError if it was not given.
    const std::string& get(const std::string& name) const;
    std::string getOrDefault(const std::string& name, const std::string& deflt) const;
    // The value parsed as a number; FatalError naming the option if it is not one.
    double getScalar(const std::string& name) const;
    long getLabel(const std::string& name) const;

    // Positional arguments, in order.
    const std::vector<std::string>& arguments() const { return arguments_; }
    const std::string& argument(std::size_t i) const;

    // The command line as given (for the banner and logs).
    const std::string& commandLine() const { return commandLine_; }

    // Names of the registered options (without '-').
    std::vector<std::string> optionNames() const;

private:
    struct Option
    {
        std::string name;
        std::string argName; // empty: a switch
        std::string description;
    };

    const Option* findOption(const std::string& name) const;

    std::string executable_;
    std::string synopsis_;
    std::vector<Option> options_;
    std::vector<std::pair<std::string, std::string>> argumentSpecs_;
    std::vector<std::string> notes_;
    bool banner_ = true;

    bool help_ = false;
    std::map<std::string, std::string> given_;
    std::vector<std::string> arguments_;
    std::filesystem::path caseDir_;
    std::string commandLine_;
};

// Number of threads the application will use (omp_get_max_threads, or 1 without OpenMP).
int nThreads();

} // namespace packFoam
