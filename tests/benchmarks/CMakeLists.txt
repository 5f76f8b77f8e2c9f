# Google Benchmark programs (not run by ctest: speed is measured here, never in tests).
# Each <name>Benchmark.C becomes an executable <name>Benchmark linked to the libraries it
# needs; run e.g. build/tests/benchmarks/insertionBenchmark --benchmark_repetitions=5
# --benchmark_report_aggregates_only=true and quote medians (doc/performance.md).
file(GLOB _benchmarks ${CMAKE_CURRENT_SOURCE_DIR}/*Benchmark.C)
foreach(src ${_benchmarks})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE packFoamIntegration packFoamInsertion packFoamDistributions
    packFoamIO benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PACKFOAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
