#include "contactHistory.H"

#include "error.H"
#include "fileOps.H"

namespace packFoam
{

std::filesystem::path contactHistoryFile(const std::filesystem::path& timeDir,
                                         const std::string& cloudName)
{
    return timeDir / "lagrangian" / cloudName / "contactHistory";
}

void writeContactHistory(const std::filesystem::path& file, const ContactHistory& records,
                         WriteFormat fmt, const std::string& location)
{
    std::string out = foamListHeader("contactHistoryList", location, file.filename().string(),
                                     fmt, 64);
    out += '\n';
    appendNumber(out, (long long)records.size());
    if (fmt == WriteFormat::binary)
    {
        out += "\n(";
        out.reserve(out.size() + records.size() * 40 + 4);
        for (const ContactHistoryRecord& r : records)
        {
            const std::int64_t ids[2] = {r.idI, r.idJ};
            out.append(reinterpret_cast<const char*>(ids), sizeof(ids));
            out.append(reinterpret_cast<const char*>(r.deltaT.data()), 3 * sizeof(double));
        }
        out += ")\n";
    }
    else
    {
        out += "\n(\n";
        for (const ContactHistoryRecord& r : records)
        {
            out += '(';
            appendNumber(out, (long long)r.idI);
            out += ' ';
            appendNumber(out, (long long)r.idJ);
            out += " (";
            appendNumber(out, r.deltaT.x(), exactPrecision);
            out += ' ';
            appendNumber(out, r.deltaT.y(), exactPrecision);
            out += ' ';
            appendNumber(out, r.deltaT.z(), exactPrecision);
            out += "))\n";
        }
        out += ")\n";
    }
    out += foamFileFooter();
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    writeFileAtomic(file, out);
}

ContactHistory readContactHistory(const std::filesystem::path& file)
{
    const FoamFileData f = readFoamFile(file);
    checkFoamClass(f, "contactHistoryList");
    FoamBodyReader r(f);
    long long n = -1;
    const FoamBodyReader::Open how = r.openList(n);
    if (how == FoamBodyReader::Open::uniform) r.fail("a contact history cannot be a uniform list");
    ContactHistory out;
    if (how == FoamBodyReader::Open::empty) {}
    else if (f.format == WriteFormat::binary)
    {
        if (how == FoamBodyReader::Open::uncounted) r.fail("a binary list needs its size N before '('");
        out.resize(std::size_t(n));
        for (ContactHistoryRecord& c : out)
        {
            c.idI = r.rawLabel();
            c.idJ = r.rawLabel();
            c.deltaT.x() = r.rawScalar();
            c.deltaT.y() = r.rawScalar();
            c.deltaT.z() = r.rawScalar();
        }
    }
    else
    {
        while (!r.peekIs(')'))
        {
            if (r.pos() >= f.text.size()) r.fail("end of file inside the list (missing ')')");
            if (n >= 0 && (long long)out.size() == n) break; // closeList reports the extra entry
            ContactHistoryRecord c;
            r.expect('(');
            c.idI = r.readInteger();
            c.idJ = r.readInteger();
            r.expect('(');
            c.deltaT.x() = r.readScalar();
            c.deltaT.y() = r.readScalar();
            c.deltaT.z() = r.readScalar();
            r.expect(')');
            r.expect(')');
            out.push_back(c);
        }
        if (n >= 0 && (long long)out.size() < n)
            r.fail("the list declares " + std::to_string(n) + " records but ends after "
                   + std::to_string(out.size()));
    }
    r.closeList(how);
    return out;
}

} // namespace packFoam
