#include "argList.H"

#include "error.H"
#include "version.H"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <sstream>
#include <unistd.h>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

namespace packFoam
{

namespace fs = std::filesystem;

int nThreads()
{
#ifdef PACKFOAM_OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

argList::argList(std::string executable, std::string synopsis)
: executable_(std::move(executable)), synopsis_(std::move(synopsis))
{
    addOption("case", "DIR", "case directory (default: the current directory)");
    addBoolOption("dry-run", "read and check everything, write nothing");
    addOption("time", "RANGES",
              "select times: 0.01 | 0:0.02 | :0.01 | 0.01: | comma-separated list");
    addBoolOption("latestTime", "select the latest time only");
    addBoolOption("noZero", "exclude time 0 from the selection");
    addBoolOption("noFunctionObjects", "do not run the function objects of controlDict");
    addBoolOption("help", "print this usage and exit");
    caseDir_ = fs::current_path();
}

void argList::addBoolOption(const std::string& name, const std::string& description)
{
    removeOption(name);
    options_.push_back({name, "", description});
}

void argList::addOption(const std::string& name, const std::string& argName,
                        const std::string& description)
{
    removeOption(name);
    options_.push_back({name, argName.empty() ? "VALUE" : argName, description});
}

void argList::addArgument(const std::string& argName, const std::string& description)
{
    argumentSpecs_.emplace_back(argName, description);
}

void argList::removeOption(const std::string& name)
{
    options_.erase(std::remove_if(options_.begin(), options_.end(),
                                  [&](const Option& o) { return o.name == name; }),
                   options_.end());
}

void argList::noTimeOptions()
{
    removeOption("time");
    removeOption("latestTime");
    removeOption("noZero");
}

void argList::addNote(const std::string& note) { notes_.push_back(note); }

const argList::Option* argList::findOption(const std::string& name) const
{
    for (const auto& o : options_)
        if (o.name == name) return &o;
    return nullptr;
}

std::vector<std::string> argList::optionNames() const
{
    std::vector<std::string> n;
    for (const auto& o : options_) n.push_back(o.name);
    return n;
}

void argList::parse(int argc, const char* const argv[])
{
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
    parse(args);
}

void argList::parse(const std::vector<std::string>& args)
{
    given_.clear();
    arguments_.clear();
    help_ = false;
    commandLine_ = executable_;
    for (const auto& a : args) commandLine_ += " " + a;

    for (std::size_t i = 0; i < args.size(); ++i)
    {
        const std::string& a = args[i];
        const bool looksLikeOption = a.size() > 1 && a[0] == '-'
            && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.');
        if (!looksLikeOption)
        {
            arguments_.push_back(a);
            continue;
        }
        std::string name = a.substr(a[1] == '-' ? 2 : 1);
        if (name == "h" || name == "doc") name = "help";
        const Option* opt = findOption(name);
        if (!opt && name == "parallel")
            throw FatalError("option '" + a + "' of " + executable_
                             + ": MPI domain decomposition is not available yet in packFoam; every "
                               "application runs as one process.\n"
                               "Instead: threads (OpenMP) share one case's work, set by nThreads in the "
                               "solver sub-dictionary of system/controlDict (solver { nThreads 8; }, 0: "
                               "OMP_NUM_THREADS or all cores); run many cases at once with packSweep.");
        if (!opt)
        {
            const std::string near = nearestWord(name, optionNames());
            throw FatalError("unknown option '" + a + "' for " + executable_
                             + (near.empty() ? "" : " (did you mean '-" + near + "'?)")
                             + "\nRun '" + executable_ + " -help' for the list of options.");
        }
        if (opt->name == "help")
        {
            help_ = true;
            continue;
        }
        if (opt->argName.empty())
        {
            given_[opt->name] = "";
            continue;
        }
        if (i + 1 >= args.size())
            throw FatalError("option '-" + opt->name + "' of " + executable_ + " needs a value ("
                             + opt->argName + ")");
        given_[opt->name] = args[++i];
    }

    if (help_) return;

    if (arguments_.size() != argumentSpecs_.size())
    {
        std::string expected;
        for (const auto& s : argumentSpecs_) expected += " " + s.first;
        std::string got;
        for (const auto& s : arguments_) got += " '" + s + "'";
        throw FatalError(executable_ + " expects " + std::to_string(argumentSpecs_.size())
                         + " argument(s)" + (expected.empty() ? "" : ":" + expected) + ", found "
                         + std::to_string(arguments_.size()) + (got.empty() ? "" : ":" + got)
                         + "\nRun '" + executable_ + " -help' for the usage.");
    }

    if (found("case"))
    {
        const fs::path dir = get("case");
        std::error_code ec;
        if (!fs::is_directory(dir, ec))
            throw FatalError("case directory '" + dir.string() + "' (from -case) does not exist");
        caseDir_ = fs::absolute(dir).lexically_normal();
        std::string s = caseDir_.string();
        while (s.size() > 1 && s.back() == '/') s.pop_back();
        caseDir_ = s;
    }
    else
    {
        caseDir_ = fs::current_path();
    }
    // OpenFOAM dictionaries may refer to $FOAM_CASE (e.g. in #include).
    ::setenv("FOAM_CASE", caseDir_.c_str(), 1);
    ::setenv("FOAM_CASENAME", caseDir_.filename().c_str(), 1);
}

bool argList::found(const std::string& name) const { return given_.count(name) > 0; }

const std::string& argList::get(const std::string& name) const
{
    auto it = given_.find(name);
    if (it == given_.end())
        throw FatalError("option '-" + name + "' of " + executable_ + " was not given");
    return it->second;
}

std::string argList::getOrDefault(const std::string& name, const std::string& deflt) const
{
    return found(name) ? get(name) : deflt;
}

double argList::getScalar(const std::string& name) const
{
    const std::string& v = get(name);
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || errno == ERANGE)
        throw FatalError("option '-" + name + "': expected a number, found '" + v + "'");
    return x;
}

long argList::getLabel(const std::string& name) const
{
    const std::string& v = get(name);
    char* end = nullptr;
    errno = 0;
    const long x = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || errno == ERANGE)
        throw FatalError("option '-" + name + "': expected an integer, found '" + v + "'");
    return x;
}

const std::string& argList::argument(std::size_t i) const
{
    if (i >= arguments_.size())
        throw FatalError(executable_ + ": argument " + std::to_string(i + 1) + " was not given");
    return arguments_[i];
}

void argList::printUsage(std::ostream& os) const
{
    os << "\nUsage: " << executable_ << " [OPTIONS]";
    for (const auto& s : argumentSpecs_) os << " <" << s.first << ">";
    os << "\n";
    if (!synopsis_.empty()) os << "\n" << synopsis_ << "\n";
    if (!argumentSpecs_.empty())
    {
        os << "\nArguments:\n";
        for (const auto& s : argumentSpecs_)
            os << "  " << std::left << std::setw(24) << ("<" + s.first + ">") << s.second << "\n";
    }
    os << "\nOptions:\n";
    std::vector<Option> sorted = options_;
    std::sort(sorted.begin(), sorted.end(),
              [](const Option& a, const Option& b) { return a.name < b.name; });
    for (const auto& o : sorted)
    {
        std::string lhs = "-" + o.name + (o.argName.empty() ? "" : " <" + o.argName + ">");
        os << "  " << std::left << std::setw(24) << lhs;
        if (lhs.size() > 24) os << "\n  " << std::string(24, ' ');
        os << o.description << "\n";
    }
    for (const auto& n : notes_) os << "\n" << n << "\n";
    os << "\nUsing: packFoam " << version() << " (git " << gitHash() << ")\n\n";
}

void argList::printBanner(std::ostream& os) const
{
    char host[256] = "unknown";
    ::gethostname(host, sizeof(host) - 1);
    const std::time_t now = std::time(nullptr);
    std::tm tmNow{};
    ::localtime_r(&now, &tmNow);
    char date[64], clock[64];
    std::strftime(date, sizeof(date), "%b %d %Y", &tmNow);
    std::strftime(clock, sizeof(clock), "%H:%M:%S", &tmNow);

    os << "/*---------------------------------------------------------------------------*\\\n"
          "| packFoam: DEM packing of polydisperse micro-spheres                         |\n"
       << "| Version:  " << std::left << std::setw(66)
       << (version() + " (git " + gitHash() + ")") << "|\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "Build  : " << version() << "-" << gitHash() << "\n"
       << "Exec   : " << commandLine_ << "\n"
       << "Date   : " << date << "\n"
       << "Time   : " << clock << "\n"
       << "Host   : " << host << "\n"
       << "PID    : " << ::getpid() << "\n"
       << "Case   : " << caseDir_.string() << "\n"
       << "nProcs : 1\n"
#ifdef PACKFOAM_OPENMP
       << "Threads: " << nThreads() << " (OpenMP)\n"
#else
       << "Threads: 1 (built without OpenMP)\n"
#endif
       ;
    if (dryRun()) os << "Dry run: reading and checking only, nothing will be written\n";
    os << "\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
       << std::endl;
}

} // namespace packFoam
