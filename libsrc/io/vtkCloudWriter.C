#include "vtkCloudWriter.H"
#include "vtkWriteAtomic.H"

#include "error.H"
#include "fileOps.H"
#include "messageStream.H"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataWriter.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <unistd.h>

namespace packFoam
{

namespace fs = std::filesystem;

void VtkExtraFields::addScalar(const std::string& name, const std::vector<scalar>& values)
{
    scalars_.push_back({name, &values});
}

void VtkExtraFields::addVector(const std::string& name, const std::vector<vector>& values)
{
    vectors_.push_back({name, &values});
}

void VtkExtraFields::addLabel(const std::string& name, const std::vector<label>& values)
{
    labels_.push_back({name, &values});
}

namespace
{

// A vtkDoubleArray over existing memory (no copy; VTK does not free it). The writer only
// reads, so the const_cast is safe.
vtkSmartPointer<vtkDoubleArray> wrapDoubles(const std::string& name, const double* data,
                                            std::size_t nTuples, int nComponents)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(nComponents);
    a->SetArray(const_cast<double*>(data), vtkIdType(nTuples * std::size_t(nComponents)), 1);
    return a;
}

void checkSize(const std::string& name, std::size_t size, std::size_t n)
{
    if (size != n)
        throw FatalError("VTK output: field " + name + " has " + std::to_string(size)
                         + " values for " + std::to_string(n) + " particles");
}

} // namespace

void writeCloudVtp(const fs::path& file, const ParticleCloud& cloud, const VtkExtraFields& extra)
{
    cloud.check();
    const std::size_t n = cloud.size();

    vtkNew<vtkPolyData> poly;
    {
        vtkNew<vtkPoints> points;
        points->SetData(wrapDoubles("Points", cloud.position().data()->data(), n, 3));
        poly->SetPoints(points);
    }
    {
        // One vertex cell per point: offsets 0..N, connectivity 0..N-1.
        vtkNew<vtkIdTypeArray> offsets;
        vtkNew<vtkIdTypeArray> connectivity;
        offsets->SetNumberOfValues(vtkIdType(n + 1));
        connectivity->SetNumberOfValues(vtkIdType(n));
        for (std::size_t i = 0; i < n; ++i)
        {
            offsets->SetValue(vtkIdType(i), vtkIdType(i));
            connectivity->SetValue(vtkIdType(i), vtkIdType(i));
        }
        offsets->SetValue(vtkIdType(n), vtkIdType(n));
        vtkNew<vtkCellArray> verts;
        verts->SetData(offsets, connectivity);
        poly->SetVerts(verts);
    }

    vtkPointData* pd = poly->GetPointData();
    const std::vector<scalar> d = cloud.diameter();
    pd->AddArray(wrapDoubles("radius", cloud.radius().data(), n, 1));
    pd->AddArray(wrapDoubles("d", d.data(), n, 1));
    pd->AddArray(wrapDoubles("U", cloud.U().data()->data(), n, 3));
    pd->AddArray(wrapDoubles("omega", cloud.omega().data()->data(), n, 3));
    {
        vtkNew<vtkIntArray> a;
        a->SetName("typeId");
        static_assert(sizeof(int) == sizeof(std::int32_t), "int must be 32 bits");
        a->SetArray(reinterpret_cast<int*>(const_cast<std::int32_t*>(cloud.typeId().data())),
                    vtkIdType(n), 1);
        pd->AddArray(a);
    }
    {
        vtkNew<vtkTypeInt64Array> a;
        a->SetName("origId");
        static_assert(sizeof(vtkTypeInt64) == sizeof(label), "label must be 64 bits");
        a->SetArray(reinterpret_cast<vtkTypeInt64*>(const_cast<label*>(cloud.origId().data())),
                    vtkIdType(n), 1);
        pd->AddArray(a);
    }
    for (const auto& f : extra.scalars())
    {
        checkSize(f.name, f.values->size(), n);
        pd->AddArray(wrapDoubles(f.name, f.values->data(), n, 1));
    }
    for (const auto& f : extra.vectors())
    {
        checkSize(f.name, f.values->size(), n);
        pd->AddArray(wrapDoubles(f.name, f.values->data()->data(), n, 3));
    }
    for (const auto& f : extra.labels())
    {
        checkSize(f.name, f.values->size(), n);
        vtkNew<vtkTypeInt64Array> a;
        a->SetName(f.name.c_str());
        a->SetArray(reinterpret_cast<vtkTypeInt64*>(const_cast<label*>(f.values->data())),
                    vtkIdType(n), 1);
        pd->AddArray(a);
    }
    // ParaView colours by the active scalars and uses them for Point Gaussian by default.
    pd->SetActiveScalars("radius");
    pd->SetActiveVectors("U");

    writePolyAtomic(poly, file);
}


void writeBoxVtp(const fs::path& file, const vector& lo, const vector& hi)
{
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (int k = 0; k < 8; ++k)
    {
        // OpenFOAM hex numbering, as in boxMesh.H.
        const bool x = (k == 1 || k == 2 || k == 5 || k == 6);
        const bool y = (k == 2 || k == 3 || k == 6 || k == 7);
        const bool z = k >= 4;
        points->InsertNextPoint(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
    }
    const vtkIdType faces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                   {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIntArray> patch;
    patch->SetName("patch");
    for (int f = 0; f < 6; ++f)
    {
        polys->InsertNextCell(4, faces[f]);
        patch->InsertNextValue(f);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetPolys(polys);
    poly->GetCellData()->AddArray(patch);
    writePolyAtomic(poly, file);
}

// ---------------------------------------------------------------------------------------

static std::string xmlEscape(const std::string& s)
{
    std::string out;
    for (char c : s)
    {
        switch (c)
        {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

void writePvd(const fs::path& file, const std::vector<VtkSeriesStep>& steps)
{
    std::string out;
    out += "<?xml version=\"1.0\"?>\n";
    out += "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n";
    out += "  <Collection>\n";
    for (const VtkSeriesStep& s : steps)
    {
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof(buf), s.time, std::chars_format::general, 17);
        out += "    <DataSet timestep=\"" + std::string(buf, r.ptr)
               + "\" group=\"\" part=\"0\" file=\"" + xmlEscape(s.file) + "\"/>\n";
    }
    out += "  </Collection>\n";
    out += "</VTKFile>\n";
    std::error_code ec;
    if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
    writeFileAtomic(file, out);
}

std::vector<VtkSeriesStep> readPvd(const fs::path& file)
{
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(file.c_str());
    if (parser->Parse() != 1 || !parser->GetRootElement())
        throw FatalIOError("not a readable XML file", file.string(), 0);
    vtkXMLDataElement* root = parser->GetRootElement();
    const char* type = root->GetAttribute("type");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (!type || std::string(type) != "Collection" || !collection)
        throw FatalIOError("not a VTK Collection (.pvd) file", file.string(), 0);
    std::vector<VtkSeriesStep> steps;
    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
    {
        vtkXMLDataElement* e = collection->GetNestedElement(i);
        if (std::string(e->GetName()) != "DataSet") continue;
        const char* t = e->GetAttribute("timestep");
        const char* f = e->GetAttribute("file");
        if (!f) throw FatalIOError("DataSet without a file attribute", file.string(), 0);
        VtkSeriesStep s;
        s.time = t ? std::strtod(t, nullptr) : 0.0;
        s.file = f;
        steps.push_back(s);
    }
    return steps;
}

// ---------------------------------------------------------------------------------------

VtkCloudSeries::VtkCloudSeries(const fs::path& vtkDir, std::string baseName)
    : dir_(vtkDir), baseName_(std::move(baseName))
{
    if (fs::exists(pvdFile())) steps_ = readPvd(pvdFile());
}

int VtkCloudSeries::indexOf(const std::string& file) const
{
    const std::string prefix = baseName_ + "_";
    const std::string suffix = ".vtp";
    if (file.size() <= prefix.size() + suffix.size() || file.rfind(prefix, 0) != 0
        || file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
        return -1;
    const std::string digits = file.substr(prefix.size(), file.size() - prefix.size() - suffix.size());
    int v = -1;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    return (r.ec == std::errc() && r.ptr == digits.data() + digits.size()) ? v : -1;
}

static bool sameTime(double a, double b)
{
    return a == b || std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

std::vector<VtkSeriesStep> VtkCloudSeries::truncateAfter(double time)
{
    std::vector<VtkSeriesStep> kept, dropped;
    for (const VtkSeriesStep& s : steps_)
        (s.time < time || sameTime(s.time, time) ? kept : dropped).push_back(s);
    if (!dropped.empty())
    {
        steps_.swap(kept);
        writePvd(pvdFile(), steps_);
    }
    return dropped;
}

fs::path VtkCloudSeries::write(double time, const ParticleCloud& cloud, const VtkExtraFields& extra)
{
    if (!std::isfinite(time)) throw FatalError("VTK series: time " + std::to_string(time) + " is not finite");

    // Same time: replace in place, reuse its file.
    for (VtkSeriesStep& s : steps_)
    {
        if (sameTime(s.time, time))
        {
            const fs::path file = dir_ / s.file;
            writeCloudVtp(file, cloud, extra);
            s.time = time;
            writePvd(pvdFile(), steps_);
            return file;
        }
    }
    if (!steps_.empty() && time < steps_.back().time)
    {
        warning("VTK series " + pvdFile().string() + ": writing time " + std::to_string(time)
                + " before the last step " + std::to_string(steps_.back().time)
                + "; dropping the later steps (restart from an earlier time)");
        std::vector<VtkSeriesStep> kept;
        for (const VtkSeriesStep& s : steps_)
            if (s.time < time) kept.push_back(s);
        steps_.swap(kept);
    }
    int index = 0;
    for (const VtkSeriesStep& s : steps_) index = std::max(index, indexOf(s.file) + 1);
    const std::string name = baseName_ + "_" + std::to_string(index) + ".vtp";
    const fs::path file = dir_ / name;
    writeCloudVtp(file, cloud, extra); // the .vtp first: the .pvd never names a missing file
    steps_.push_back({time, name});
    writePvd(pvdFile(), steps_);
    return file;
}

} // namespace packFoam
