# Every test*.C here (a model's test is its file: no list to extend). The collision rig
# (headOnCollision.H, libsrc/integration: the solver's Stepper) is under test too.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test*.C)
packfoam_add_unit_test(testInteractions
  SOURCES ${_sources}
  LIBS packFoamInteractions packFoamIntegration)
