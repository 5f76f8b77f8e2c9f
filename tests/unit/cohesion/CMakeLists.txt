packfoam_add_unit_test(testCohesion
  SOURCES testLennardJonesGap.C testCohesionDynamics.C testCohesionPass.C
  LIBS packFoamIntegration)
target_include_directories(testCohesion PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../integration)
