// Helper for the kill -9 test: writes time directories through TimeDirWriter in an
// endless loop until it is killed.
//   timeDirKillHelper CASE NFILES FILESIZE READYFILE
// READYFILE is created after the first directory is committed, so the test can time its
// kill from when the writing loop runs (a loaded machine may take long to start us).
// Each file of directory <name> starts with "name <name> file <k>\n", is padded to
// exactly FILESIZE bytes and ends with "END\n"; it is written in 4 KiB chunks, each
// flushed, so that a kill lands mid-file most of the time. Names cycle over 25 values,
// so later rounds replace existing directories (the exchange path of commit()).
#include "TimeDirWriter.H"
#include "timeNames.H"

#include <cstdlib>
#include <fstream>
#include <string>

int main(int argc, char* argv[])
{
    if (argc != 5) return 2;
    const std::filesystem::path caseDir = argv[1];
    const int nFiles = std::atoi(argv[2]);
    const std::size_t size = std::size_t(std::atol(argv[3]));
    packFoam::TimeDirWriter::cleanStale(caseDir);
    for (long iter = 0;; ++iter)
    {
        const std::string name = packFoam::timeName(1e-3 * double(1 + iter % 25) + 1e-9 * double(iter % 7), 12);
        packFoam::TimeDirWriter w(caseDir, name);
        w.setSync(false); // atomicity against kill -9 does not need fsync
        for (int k = 0; k < nFiles; ++k)
        {
            std::string content = "name " + name + " file " + std::to_string(k) + " iter "
                + std::to_string(iter) + "\n";
            content.resize(size - 4, 'x');
            content += "END\n";
            std::ofstream os(w.path() / ("f" + std::to_string(k)), std::ios::binary);
            for (std::size_t at = 0; at < content.size(); at += 4096)
            {
                os.write(content.data() + at, std::streamsize(std::min<std::size_t>(4096, content.size() - at)));
                os.flush();
            }
        }
        w.commit();
        if (iter == 0) std::ofstream(argv[4]) << "ready\n";
    }
}
