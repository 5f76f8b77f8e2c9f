# Particle state (structure of arrays) and OpenFOAM lagrangian I/O.
add_library(packFoamParticles particleCloud.C foamListIO.C lagrangianIO.C contactHistory.C
  boxMesh.C cloudCheck.C material.C stateIO.C)
target_include_directories(packFoamParticles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamParticles PUBLIC packFoamDictionary packFoamGeometry)
