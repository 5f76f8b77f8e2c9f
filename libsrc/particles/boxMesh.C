#include "boxMesh.H"

#include "error.H"
#include "fileOps.H"
#include "foamListIO.H"

namespace packFoam
{

const char* const boxPatchNames[6] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

void writeBoxMesh(const std::filesystem::path& caseDir, const vector& lo, const vector& hi,
                  const std::string& patchType)
{
    writeBoxMesh(caseDir, lo, hi, {patchType, patchType, patchType, patchType, patchType, patchType});
}

void writeBoxMesh(const std::filesystem::path& caseDir, const vector& lo, const vector& hi,
                  const std::array<std::string, 6>& patchTypes)
{
    for (int k = 0; k < 3; ++k)
    {
        if (!(lo[k] < hi[k]))
            throw FatalError("writeBoxMesh: box lower corner must be below the upper corner in "
                             "every direction");
    }
    for (int p = 0; p < 6; ++p)
    {
        const std::string& t = patchTypes[std::size_t(p)];
        if (t.empty() || t.find_first_of(" \t\n;{}()\"") != std::string::npos)
            throw FatalError("writeBoxMesh: patch type '" + t + "' of " + boxPatchNames[p] + " is not a word");
    }
    for (int axis = 0; axis < 3; ++axis)
    {
        const bool c0 = patchTypes[std::size_t(2 * axis)] == "cyclic";
        const bool c1 = patchTypes[std::size_t(2 * axis + 1)] == "cyclic";
        if (c0 != c1)
            throw FatalError(std::string("writeBoxMesh: ") + boxPatchNames[2 * axis] + " is "
                             + patchTypes[std::size_t(2 * axis)] + " but " + boxPatchNames[2 * axis + 1] + " is "
                             + patchTypes[std::size_t(2 * axis + 1)]
                             + ": a periodic axis needs both faces cyclic");
    }
    const std::filesystem::path dir = caseDir / "constant" / "polyMesh";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw FatalError("cannot create directory " + dir.string() + ": " + ec.message());

    const vector points[8] = {
        {lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
        {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
        {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
    // Outward normals by the right-hand rule.
    const int faces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                             {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
    const std::string location = "constant/polyMesh";
    const std::string end = foamFileFooter();

    std::string out = foamListHeader("vectorField", location, "points", WriteFormat::ascii);
    appendVectorList(out, points, 8, WriteFormat::ascii, exactPrecision);
    writeFileAtomic(dir / "points", out + end);

    out = foamListHeader("faceList", location, "faces", WriteFormat::ascii);
    out += "\n6\n(\n";
    for (const auto& f : faces)
    {
        out += "4(" + std::to_string(f[0]) + ' ' + std::to_string(f[1]) + ' '
               + std::to_string(f[2]) + ' ' + std::to_string(f[3]) + ")\n";
    }
    out += ")\n";
    writeFileAtomic(dir / "faces", out + end);

    // OpenFOAM's owner file carries the mesh sizes in a `note`; foamListHeader has no note,
    // so insert it after the class line.
    out = foamListHeader("labelList", location, "owner", WriteFormat::ascii);
    {
        const std::string classLine = "    class       labelList;\n";
        const std::size_t at = out.find(classLine);
        if (at != std::string::npos)
            out.insert(at + classLine.size(),
                       "    note        \"nPoints:8 nCells:1 nFaces:6 nInternalFaces:0\";\n");
    }
    out += "\n6\n(\n0\n0\n0\n0\n0\n0\n)\n";
    writeFileAtomic(dir / "owner", out + end);

    out = foamListHeader("labelList", location, "neighbour", WriteFormat::ascii);
    out += "\n0\n(\n)\n";
    writeFileAtomic(dir / "neighbour", out + end);

    out = foamListHeader("polyBoundaryMesh", location, "boundary", WriteFormat::ascii);
    out += "\n6\n(\n";
    for (int p = 0; p < 6; ++p)
    {
        const std::string& type = patchTypes[std::size_t(p)];
        out += "    " + std::string(boxPatchNames[p]) + "\n    {\n";
        out += "        type            " + type + ";\n";
        if (type == "wall" || type == "cyclic") out += "        inGroups        1(" + type + ");\n";
        out += "        nFaces          1;\n";
        out += "        startFace       " + std::to_string(p) + ";\n";
        if (type == "cyclic")
        {
            // The partner: the other face of the same axis (p ^ 1). No `transform` entry:
            // OpenFOAM finds the translation from the two (parallel, matching) faces.
            out += "        matchTolerance  0.0001;\n";
            out += "        neighbourPatch  " + std::string(boxPatchNames[p ^ 1]) + ";\n";
        }
        out += "    }\n";
    }
    out += ")\n";
    writeFileAtomic(dir / "boundary", out + end);
}

std::vector<std::string> writeFvStubs(const std::filesystem::path& caseDir)
{
    const std::filesystem::path dir = caseDir / "system";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw FatalError("cannot create directory " + dir.string() + ": " + ec.message());
    const std::string note = "// For OpenFOAM's tools only (foamToVTK, ParaView's reader read it with the mesh);\n"
                             "// packFoam solves no field equation and reads no schemes or solvers.\n\n";
    std::vector<std::string> written;
    if (!std::filesystem::exists(dir / "fvSchemes", ec))
    {
        std::string out = foamListHeader("dictionary", "system", "fvSchemes", WriteFormat::ascii) + "\n" + note;
        for (const char* sub : {"ddtSchemes", "gradSchemes", "divSchemes", "laplacianSchemes"})
            out += std::string(sub) + "\n{\n    default         none;\n}\n\n";
        out += "interpolationSchemes\n{\n    default         linear;\n}\n\n";
        out += "snGradSchemes\n{\n    default         corrected;\n}\n\n";
        while (!out.empty() && out.back() == '\n') out.pop_back();
        writeFileAtomic(dir / "fvSchemes", out + foamFileFooter());
        written.push_back("system/fvSchemes");
    }
    if (!std::filesystem::exists(dir / "fvSolution", ec))
    {
        std::string out = foamListHeader("dictionary", "system", "fvSolution", WriteFormat::ascii) + "\n" + note;
        out += "solvers\n{\n}";
        writeFileAtomic(dir / "fvSolution", out + foamFileFooter());
        written.push_back("system/fvSolution");
    }
    return written;
}

} // namespace packFoam
