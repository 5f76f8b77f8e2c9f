# Velocity Verlet, the time-step advisor and the stability guards.
add_library(packFoamIntegration timeStepAdvisor.C stabilityGuard.C solverControls.C solverSetup.C initialState.C)
target_include_directories(packFoamIntegration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamIntegration PUBLIC packFoamInteractions packFoamCase PRIVATE packFoamStructure)
