# Structure of a packing, freud-like: construct with settings, compute(), getters;
# no printing, no files (the utilities postRDF and postG6 do the I/O): pair search within a
# distance (cell grid, minimum image), the radial distribution function total and per
# species pair, its peaks, bond order psi6 / q6 (GSL spherical harmonics), the bond-order
# correlation G6(r), averages over samples with standard errors.
add_library(packFoamStructure pairSearch.C radialDistribution.C peakFinder.C
  sphericalHarmonics.C bondOrder.C bondCorrelation.C sampleStatistics.C overlaps.C)
target_include_directories(packFoamStructure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamStructure PUBLIC packFoamNeighbours packFoamGeometry packFoamParticles
  packFoamDictionary PRIVATE GSL::gsl GSL::gslcblas)

# The case side shared by postRDF and postG6: realizations (-cases), times, bulk regions.
add_library(packFoamStructureCase realizations.C)
target_include_directories(packFoamStructureCase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamStructureCase PUBLIC packFoamStructure packFoamPostProcessing packFoamAnalysis packFoamCase)
