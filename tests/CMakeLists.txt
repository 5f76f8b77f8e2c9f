# Unit tests (GoogleTest), case tests (executables on tiny cases) and benchmarks.
find_package(GTest REQUIRED)
include(GoogleTest)

# The suites' shared scaffolding (header only): tests/common/testCase.H, TemporaryCase and
# the small checks every suite may use.
add_library(packFoamTestCommon INTERFACE)
target_include_directories(packFoamTestCommon INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(packFoamTestCommon INTERFACE packFoamCore GTest::gtest)

# packfoam_add_unit_test(<name> SOURCES a.C b.C LIBS lib1 lib2)
# Builds one GoogleTest executable (linked with packFoamTestCommon) and registers each TEST
# with ctest.
function(packfoam_add_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} packFoamTestCommon GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PACKFOAM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PACKFOAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "PACKFOAM_ETC=${PROJECT_SOURCE_DIR}/etc")
endfunction()

file(GLOB _unitDirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${_unitDirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/case/CMakeLists.txt)
  add_subdirectory(case)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/CMakeLists.txt)
  add_subdirectory(openfoam)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/architecture/CMakeLists.txt)
  add_subdirectory(architecture)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reliability/CMakeLists.txt)
  add_subdirectory(reliability)
endif()

if(PACKFOAM_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
