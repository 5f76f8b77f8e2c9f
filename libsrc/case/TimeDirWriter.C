#include "TimeDirWriter.H"

#include "error.H"
#include "messageStream.H"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/types.h>
#include <unistd.h>
#include <vector>

namespace packFoam
{

namespace fs = std::filesystem;

namespace
{

const std::string writingTag = ".writing-";
const std::string oldTag = ".old-";
const std::string purgingTag = ".purging-";

std::atomic<int> dryRunCounter{0};

void fsyncPath(const fs::path& p, bool directory)
{
    const int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

void syncTree(const fs::path& dir)
{
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    {
        std::error_code ec2;
        if (it->is_regular_file(ec2)) fsyncPath(it->path(), false);
        else if (it->is_directory(ec2)) fsyncPath(it->path(), true);
    }
    fsyncPath(dir, true);
}

#ifndef RENAME_NOREPLACE
#define RENAME_NOREPLACE (1 << 0)
#endif
#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE (1 << 1)
#define PACKFOAM_NO_RENAMEAT2 1
#endif

bool processAlive(long pid)
{
    if (pid <= 0) return false;
    if (pid == long(::getpid())) return false; // a name of ours from before: stale
    return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

// renameat2(RENAME_EXCHANGE / RENAME_NOREPLACE); -1 with errno as rename(2).
int renameWithFlags(const fs::path& from, const fs::path& to, unsigned flags)
{
#ifndef PACKFOAM_NO_RENAMEAT2
    return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags);
#else
    errno = ENOSYS;
    return -1;
#endif
}

} // namespace

TimeDirWriter::TimeDirWriter(const fs::path& caseDir, const std::string& timeName, bool overwrite,
                             bool dryRun)
: caseDir_(caseDir), name_(timeName), overwrite_(overwrite), dryRun_(dryRun)
{
    std::error_code ec;
    if (!overwrite_ && fs::exists(finalPath(), ec))
        throw FatalError("time directory " + finalPath().string()
                         + " exists already: remove it or allow overwriting (e.g. -overwrite)");
    if (dryRun_)
    {
        staging_ = fs::temp_directory_path() / ("packFoam-dryRun-" + std::to_string(::getpid())
                                                + "-" + std::to_string(dryRunCounter++))
            / timeName;
    }
    else
    {
        staging_ = caseDir_ / ("." + timeName + writingTag + std::to_string(::getpid()));
    }
    fs::remove_all(staging_, ec);
    fs::create_directories(staging_, ec);
    if (ec)
        throw FatalError("cannot create the staging directory " + staging_.string() + ": "
                         + ec.message());
}

TimeDirWriter::TimeDirWriter(TimeDirWriter&& o) noexcept
: caseDir_(std::move(o.caseDir_)), name_(std::move(o.name_)), staging_(std::move(o.staging_)),
  overwrite_(o.overwrite_), dryRun_(o.dryRun_), sync_(o.sync_), committed_(o.committed_)
{
    o.committed_ = true; // the moved-from writer owns nothing
    o.staging_.clear();
}

TimeDirWriter::~TimeDirWriter()
{
    std::error_code ec;
    if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
    if (dryRun_ && !staging_.empty()) fs::remove_all(staging_.parent_path(), ec);
}

void TimeDirWriter::commit()
{
    if (committed_) throw FatalError("time directory " + name_ + " was committed already");
    std::error_code ec;
    if (dryRun_)
    {
        fs::remove_all(staging_.parent_path(), ec);
        committed_ = true;
        return;
    }
    if (sync_) syncTree(staging_);

    const fs::path target = finalPath();
    const bool exists = fs::exists(target, ec);
    if (exists && !overwrite_)
        throw FatalError("time directory " + target.string() + " appeared while it was written: "
                         + "not replaced");
    if (!exists)
    {
        int rc = renameWithFlags(staging_, target, RENAME_NOREPLACE);
        if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) rc = std::rename(staging_.c_str(), target.c_str());
        if (rc != 0)
            throw FatalError("cannot rename " + staging_.string() + " to " + target.string() + ": "
                             + std::strerror(errno));
    }
    else if (renameWithFlags(staging_, target, RENAME_EXCHANGE) == 0)
    {
        // The old tree is now under the staging name.
        fs::remove_all(staging_, ec);
    }
    else
    {
        // No atomic exchange here: move the old one aside, then the new one in.
        const fs::path aside = caseDir_ / ("." + name_ + oldTag + std::to_string(::getpid()));
        fs::remove_all(aside, ec);
        if (std::rename(target.c_str(), aside.c_str()) != 0)
            throw FatalError("cannot move " + target.string() + " aside: " + std::strerror(errno));
        if (std::rename(staging_.c_str(), target.c_str()) != 0)
        {
            const std::string why = std::strerror(errno);
            std::rename(aside.c_str(), target.c_str());
            throw FatalError("cannot rename " + staging_.string() + " to " + target.string() + ": "
                             + why);
        }
        fs::remove_all(aside, ec);
    }
    if (sync_) fsyncPath(caseDir_, true);
    committed_ = true;
}

bool TimeDirWriter::isStagingName(const std::string& name, long* pid)
{
    if (name.size() < 2 || name[0] != '.') return false;
    for (const std::string& tag : {writingTag, oldTag, purgingTag})
    {
        const auto at = name.rfind(tag);
        if (at == std::string::npos || at < 2) continue;
        const std::string digits = name.substr(at + tag.size());
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        if (pid) *pid = std::stol(digits);
        return true;
    }
    return false;
}

int TimeDirWriter::cleanStale(const fs::path& caseDir, bool dryRun)
{
    int found = 0;
    std::vector<fs::path> stale;
    std::error_code ec;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec))
    {
        const std::string name = it->path().filename().string();
        long pid = 0;
        if (!isStagingName(name, &pid)) continue;
        if (processAlive(pid)) continue; // another run writing right now
        stale.push_back(it->path());
    }
    for (const fs::path& p : stale)
    {
        ++found;
        const std::string name = p.filename().string();
        const auto oldAt = name.rfind(oldTag);
        if (oldAt != std::string::npos && name.rfind(writingTag) == std::string::npos
            && name.rfind(purgingTag) == std::string::npos)
        {
            const fs::path original = caseDir / name.substr(1, oldAt - 1);
            std::error_code ec2;
            if (!fs::exists(original, ec2))
            {
                warning("time directory " + original.string()
                        + " was moved aside by a run that was killed while replacing it: "
                        + (dryRun ? "would restore it (dry run)" : "restored"));
                if (!dryRun) fs::rename(p, original, ec2);
                continue;
            }
        }
        warning("removing " + p.string() + ": a time directory left half-written by a run that "
                + "was killed" + (dryRun ? " (dry run: not removed)" : ""));
        if (!dryRun)
        {
            std::error_code ec2;
            fs::remove_all(p, ec2);
        }
    }
    return found;
}

} // namespace packFoam
