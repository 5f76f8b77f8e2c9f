// VTK output of a ParticleCloud for ParaView, through VTK's own XML writers.
//
//   VTK/particles_<index>.vtp   vtkPolyData (VTK XML PolyData, binary appended, LZ4
//                               compressed, UInt64 headers): N points (the centres [m]),
//                               N vertex cells (one per point, or ParaView's default view
//                               is empty), point arrays radius [m], d [m], U [m/s],
//                               omega [rad/s], typeId (Int32), origId (Int64), plus any
//                               extra scalar/vector/label fields a caller adds by name.
//   VTK/particles.pvd           the series (VTK XML Collection): one DataSet per write,
//                               timestep [s] strictly increasing, file relative to VTK/.
// Both are written through a hidden temporary name and renamed, the .vtp first, so a
// killed run leaves a valid .pvd naming only complete files. Opening: ParaView -> open
// VTK/particles.pvd, representation Point Gaussian, Scale Array radius (doc/output-formats.md).
// LZ4 rather than zlib: 1e6 particles write in 0.36 s instead of 2.5 s for 20% more bytes
// (VTK >= 8.1 / ParaView >= 5.5 read it).
// No VTK type appears in this header: VTK stays inside packFoamIO.
#pragma once

#include "particleCloud.H"

#include <filesystem>
#include <string>
#include <vector>

namespace packFoam
{

// Extra per-particle point arrays, by name. The vectors are referenced, not copied: they
// must outlive the write call. Sizes must equal the cloud's (FatalError otherwise).
class VtkExtraFields
{
public:
    void addScalar(const std::string& name, const std::vector<scalar>& values);
    void addVector(const std::string& name, const std::vector<vector>& values);
    void addLabel(const std::string& name, const std::vector<label>& values);

    struct Scalar { std::string name; const std::vector<scalar>* values; };
    struct Vector { std::string name; const std::vector<vector>* values; };
    struct Label { std::string name; const std::vector<label>* values; };
    const std::vector<Scalar>& scalars() const { return scalars_; }
    const std::vector<Vector>& vectors() const { return vectors_; }
    const std::vector<Label>& labels() const { return labels_; }

private:
    std::vector<Scalar> scalars_;
    std::vector<Vector> vectors_;
    std::vector<Label> labels_;
};

// Write one .vtp (atomically). FatalError on a VTK write failure or a size mismatch.
void writeCloudVtp(const std::filesystem::path& file, const ParticleCloud& cloud,
                   const VtkExtraFields& extra = {});

// The box [lo, hi] [m] as a vtkPolyData of 8 points and 6 outward-oriented quads, with a
// cell array `patch` (0..5 = xMin xMax yMin yMax zMin zMax), for VTK/walls.vtp (the walls
// do not move, so one file serves the whole series). Written atomically.
void writeBoxVtp(const std::filesystem::path& file, const vector& lo, const vector& hi);

// One entry of a .pvd collection.
struct VtkSeriesStep
{
    double time = 0;   // [s]
    std::string file;  // relative to the .pvd's directory
};

// Write a .pvd (atomically); times written with 17 significant digits.
void writePvd(const std::filesystem::path& file, const std::vector<VtkSeriesStep>& steps);
// Read a .pvd with VTK's XML parser; FatalIOError naming the file if it is not a
// Collection.
std::vector<VtkSeriesStep> readPvd(const std::filesystem::path& file);

// A time series VTK/<baseName>_<index>.vtp + VTK/<baseName>.pvd.
// On construction an existing .pvd is read back, so a restarted run appends to it.
// write(t): a step at an existing time (within 1e-12 relative) replaces it and reuses its
// file; a step before the last one drops every later step first (a restart from an earlier
// time: the later files are stale) with a warning; otherwise it appends with index one
// above the highest index in the series.
class VtkCloudSeries
{
public:
    explicit VtkCloudSeries(const std::filesystem::path& vtkDir,
                            std::string baseName = "particles");

    // Returns the .vtp written.
    std::filesystem::path write(double time, const ParticleCloud& cloud,
                                const VtkExtraFields& extra = {});

    // Forget steps after `time` (a restart from an earlier time); rewrites the .pvd and
    // returns the steps dropped, oldest first (empty: nothing changed). Their .vtp files stay
    // on disk: the restarted run writes the same indices again and replaces them as it goes.
    std::vector<VtkSeriesStep> truncateAfter(double time);

    const std::vector<VtkSeriesStep>& steps() const { return steps_; }
    std::filesystem::path pvdFile() const { return dir_ / (baseName_ + ".pvd"); }
    const std::filesystem::path& directory() const { return dir_; }

private:
    int indexOf(const std::string& file) const; // -1 if not <baseName>_<n>.vtp

    std::filesystem::path dir_;
    std::string baseName_;
    std::vector<VtkSeriesStep> steps_;
};

} // namespace packFoam
