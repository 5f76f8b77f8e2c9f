packfoam_add_unit_test(testFunctionObjects
  SOURCES testFunctionObjects.C
  LIBS packFoamFunctionObjects packFoamIntegration)
target_include_directories(testFunctionObjects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../integration)
