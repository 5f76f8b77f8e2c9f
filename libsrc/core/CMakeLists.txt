add_library(packFoamCore error.C messageStream.C version.C fileOps.C seriesFile.C caseLock.C stopSignals.C)
target_include_directories(packFoamCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(packFoamCore PRIVATE PACKFOAM_VERSION="${PROJECT_VERSION}")
# The git hash of the code that is built, refreshed at every build (cmake/gitHash.cmake).
add_custom_target(packFoamGitHash
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gitHash.H
          -P ${CMAKE_SOURCE_DIR}/cmake/gitHash.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/gitHash.H)
add_dependencies(packFoamCore packFoamGitHash)
target_include_directories(packFoamCore PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(packFoamCore PUBLIC Eigen3::Eigen)
if(PACKFOAM_OPENMP)
  target_link_libraries(packFoamCore PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(packFoamCore PUBLIC PACKFOAM_OPENMP=1)
endif()
