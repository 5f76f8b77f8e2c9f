#include "fileOps.H"
#include "error.H"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace packFoam
{

void writeFileAtomic(const fs::path& path, const std::string& content)
{
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    const fs::path tmp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
    {
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0)
            throw FatalError("cannot open " + tmp.string() + " for writing: " + std::strerror(errno));
        const char* p = content.data();
        std::size_t left = content.size();
        while (left > 0)
        {
            const ssize_t n = ::write(fd, p, left);
            if (n < 0)
            {
                if (errno == EINTR) continue;
                const std::string why = std::strerror(errno);
                ::close(fd);
                fs::remove(tmp);
                throw FatalError("cannot write " + tmp.string() + ": " + why);
            }
            p += n;
            left -= std::size_t(n);
        }
        ::fsync(fd);
        ::close(fd);
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec)
    {
        fs::remove(tmp);
        throw FatalError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
    }
}

std::string readFile(const fs::path& path)
{
    std::ifstream is(path, std::ios::binary);
    if (!is) throw FatalError("cannot open file " + path.string() + " for reading");
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

std::string expandEnv(const std::string& text)
{
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        if (text[i] != '$') { out += text[i]; continue; }
        std::size_t j = i + 1;
        std::string name;
        if (j < text.size() && text[j] == '{')
        {
            const std::size_t close = text.find('}', j);
            if (close == std::string::npos) { out += text.substr(i); break; }
            name = text.substr(j + 1, close - j - 1);
            i = close;
        }
        else
        {
            while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
            name = text.substr(i + 1, j - i - 1);
            i = j - 1;
        }
        const char* v = std::getenv(name.c_str());
        if (!v) throw FatalError("environment variable $" + name + " is not set (in '" + text + "')");
        out += v;
    }
    return out;
}

} // namespace packFoam
