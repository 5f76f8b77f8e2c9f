# Cell grid, Verlet neighbour lists with skin, contact history carried across rebuilds.
add_library(packFoamNeighbours cellGrid.C neighbourList.C)
target_include_directories(packFoamNeighbours PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamNeighbours PUBLIC packFoamGeometry packFoamParticles)
