# postVoronoi: Laguerre (radical) cells, local solid fraction and its statistics per time.
# postVoronoiLib holds the recipe (settings, one time, the files) so the unit tests run it.
add_library(postVoronoiLib STATIC postVoronoiCase.C)
target_include_directories(postVoronoiLib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(postVoronoiLib PUBLIC packFoamVoronoi packFoamPostProcessing packFoamAnalysis
  packFoamStructure)

add_executable(postVoronoi postVoronoi.C)
target_link_libraries(postVoronoi PRIVATE postVoronoiLib packFoamCase)
install(TARGETS postVoronoi RUNTIME DESTINATION bin)
