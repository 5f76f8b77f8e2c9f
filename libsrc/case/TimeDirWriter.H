// TimeDirWriter: writes one time directory so that a kill at any moment leaves either
// the complete new directory, the complete old one, or none: never a partial one.
//
//   TimeDirWriter w(caseDir, "0.001");       // creates <case>/.0.001.writing-<pid>
//   writeMyFiles(w.path());                  // callers write anything below path()
//   w.commit();                              // fsyncs, then renames it to <case>/0.001
//
// commit() replaces an existing <case>/<name> (when overwriting is allowed) with one
// atomic rename(2) exchange (renameat2 RENAME_EXCHANGE) and then removes the old tree,
// now under the hidden name; where the file system cannot exchange, the old directory is
// first renamed aside to <case>/.<name>.old-<pid> (restored at start-up if the kill came
// between the two renames). Time directories are listed by timeDirectories(), which
// ignores hidden names, so a staging directory is never taken for a time.
// Destroying a writer that was not committed removes its staging directory.
// In dry-run mode the staging directory lives in the system temporary directory and
// commit() discards it: callers run their whole write path and the case is untouched.
#pragma once

#include <filesystem>
#include <string>

namespace packFoam
{

class TimeDirWriter
{
public:
    // FatalError if <case>/<timeName> exists and `overwrite` is false (checked here, so
    // an application fails before doing the work, and again in commit()).
    TimeDirWriter(const std::filesystem::path& caseDir, const std::string& timeName,
                  bool overwrite = true, bool dryRun = false);
    ~TimeDirWriter();

    TimeDirWriter(const TimeDirWriter&) = delete;
    TimeDirWriter& operator=(const TimeDirWriter&) = delete;
    TimeDirWriter(TimeDirWriter&& other) noexcept;

    // The staging directory: write files here.
    const std::filesystem::path& path() const { return staging_; }
    // Where the directory will be after commit().
    std::filesystem::path finalPath() const { return caseDir_ / name_; }
    const std::string& timeName() const { return name_; }
    bool committed() const { return committed_; }

    // fsync every file (and directory) before the rename: protects against power loss,
    // not needed against kill -9. On by default.
    void setSync(bool sync) { sync_ = sync; }

    // Move the staging directory into place. FatalError if it cannot.
    void commit();

    // -- Case-level housekeeping ------------------------------------------------------------

    // Whether `name` is one of the hidden names this class uses, and the pid in it.
    static bool isStagingName(const std::string& name, long* pid = nullptr);
    // Remove staging directories left by killed processes (pid no longer alive), with a
    // warning each; restore a time directory moved aside whose replacement never arrived.
    // In dry-run mode only warns. Returns the number of stale directories found.
    static int cleanStale(const std::filesystem::path& caseDir, bool dryRun = false);

private:
    std::filesystem::path caseDir_;
    std::string name_;
    std::filesystem::path staging_;
    bool overwrite_;
    bool dryRun_;
    bool sync_ = true;
    bool committed_ = false;
};

} // namespace packFoam
