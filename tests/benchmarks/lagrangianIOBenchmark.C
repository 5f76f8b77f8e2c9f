// Reading and writing a time directory's lagrangian cloud (positions U omega d typeId
// origId), ascii (17 digits) and binary, for 1e5 particles. Run with
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; quote medians.
#include "lagrangianIO.H"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <random>
#include <unistd.h>

using namespace packFoam;

namespace
{
ParticleCloud cloudOf(std::size_t n)
{
    ParticleCloud c("particles");
    c.speciesNames() = {"large", "small"};
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i)
        c.addParticle(vector(160e-6 * u(rng), 160e-6 * u(rng), 200e-6 * u(rng)), i % 2 ? 2e-6 : 4e-6,
                      std::int32_t(i % 2), label(i), vector(u(rng), u(rng), u(rng)), vector(u(rng), u(rng), u(rng)));
    return c;
}
std::filesystem::path dir(const char* what)
{
    return std::filesystem::temp_directory_path() / ("pfBenchIO_" + std::string(what) + std::to_string(::getpid())) / "0";
}
void write(benchmark::State& state, WriteFormat fmt)
{
    const ParticleCloud c = cloudOf(std::size_t(state.range(0)));
    const auto d = dir("w");
    LagrangianWriteOptions o;
    o.format = fmt;
    o.precision = 17;
    for (auto _ : state) writeLagrangianCloud(d, c, o);
    state.SetItemsProcessed(state.iterations() * state.range(0));
    std::filesystem::remove_all(d.parent_path());
}
void read(benchmark::State& state, WriteFormat fmt)
{
    const ParticleCloud c = cloudOf(std::size_t(state.range(0)));
    const auto d = dir("r");
    LagrangianWriteOptions o;
    o.format = fmt;
    o.precision = 17;
    writeLagrangianCloud(d, c, o);
    for (auto _ : state) benchmark::DoNotOptimize(readLagrangianCloud(d));
    state.SetItemsProcessed(state.iterations() * state.range(0));
    std::filesystem::remove_all(d.parent_path());
}
} // namespace

BENCHMARK_CAPTURE(write, ascii, WriteFormat::ascii)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(write, binary, WriteFormat::binary)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read, ascii, WriteFormat::ascii)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(read, binary, WriteFormat::binary)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
