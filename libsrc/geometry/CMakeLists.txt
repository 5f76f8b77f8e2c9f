# The box (walls, periodic sides, regions) and the exact sphere-box volume.
add_library(packFoamGeometry box.C sphereBoxVolume.C solidFraction.C)
target_include_directories(packFoamGeometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamGeometry PUBLIC packFoamDictionary)

# Random sequential addition into the box (needs the RNG of packFoamDistributions).
add_subdirectory(insertion)
