# packFoam: DEM packing of polydisperse micro-spheres (see README.md, doc/).
cmake_minimum_required(VERSION 3.18)
project(packFoam VERSION 0.1.0 LANGUAGES CXX)

option(PACKFOAM_OPENMP   "Build with OpenMP threading"                         ON)
option(PACKFOAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviourSanitizer" OFF)
option(PACKFOAM_MPI      "Reserved for MPI domain decomposition (not implemented)" OFF)
option(PACKFOAM_TESTS    "Build unit and case tests"                            ON)
option(PACKFOAM_BENCHMARKS "Build Google Benchmark programs"                    ON)
option(PACKFOAM_NATIVE   "Tune for this machine's CPU (-march=native): Allwmake builds where it runs" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(PACKFOAM_MPI)
  message(FATAL_ERROR "PACKFOAM_MPI: MPI domain decomposition is not implemented yet")
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# std::sqrt need not set errno (packFoam never reads it): without this GCC cannot vectorise a
# loop with a square root (the contact pass's lanes, contactForces.H). Results are unchanged.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-math-errno)
endif()
# Eigen's own vectorisation of unaligned fixed-size objects (a 3-vector's dot product in a
# 2 + 1 packet) makes every loop over 3-vectors unvectorisable for GCC ("no vectype"); packFoam
# vectorises across contacts instead (contactForces.H). Same in every translation unit.
add_compile_definitions(EIGEN_UNALIGNED_VECTORIZE=0)
# -march=native: AVX2/AVX-512 and FMA for the contact kernels (doc/performance.md gives the
# gain). Results then differ from a generic build in the last bits (FMA contraction), so
# bitwise restarts need the same binary, as they always did. -DPACKFOAM_NATIVE=OFF for a
# portable binary.
if(PACKFOAM_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native PACKFOAM_HAS_MARCH_NATIVE)
  if(PACKFOAM_HAS_MARCH_NATIVE)
    add_compile_options(-march=native -ffp-contract=off)
  endif()
endif()
if(PACKFOAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()


find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
if(PACKFOAM_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

# Where #includeEtc looks when PACKFOAM_ETC is not set in the environment.
set(PACKFOAM_ETC_DIR "${CMAKE_SOURCE_DIR}/etc")

add_subdirectory(libsrc)
add_subdirectory(applications)

if(PACKFOAM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
