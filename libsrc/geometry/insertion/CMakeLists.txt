# Random sequential addition of spheres into the box, its multi-level grid and the
# independent overlap certificate.
add_library(packFoamInsertion sphereGrid.C randomSequentialAddition.C overlapCertificate.C)
target_include_directories(packFoamInsertion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamInsertion PUBLIC packFoamGeometry packFoamDistributions)
