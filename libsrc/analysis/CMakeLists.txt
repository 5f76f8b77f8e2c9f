# Analysis of a particle state (freud-like: construct with settings, compute(), getters;
# no printing, no files): the bulk region, phi, z, energies, zeta, contact statistics.
add_library(packFoamAnalysis bulkRegion.C observables.C)
target_include_directories(packFoamAnalysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamAnalysis PUBLIC packFoamNeighbours packFoamParticles packFoamGeometry packFoamDictionary)
