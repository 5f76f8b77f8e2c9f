# What every post-processing utility (postRDF, postG6, postVoronoi, postFit, ...) shares: the
# case and its selected times, the utility's settings dictionary, output folders, plain tables,
# and per-particle results written to the time directory and the VTK snapshot.
add_library(packFoamPostProcessing postCase.C postTable.C postOptions.C)
target_include_directories(packFoamPostProcessing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamPostProcessing PUBLIC packFoamAnalysis packFoamCase packFoamIO
                      packFoamGeometry packFoamParticles packFoamDictionary)
