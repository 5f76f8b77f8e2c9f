# Particle size distributions (run-time selected) and the seeded RNG (GSL MT19937).
add_library(packFoamDistributions random.C sizeDistribution.C)
target_include_directories(packFoamDistributions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamDistributions PUBLIC packFoamDictionary PRIVATE GSL::gsl GSL::gslcblas)
