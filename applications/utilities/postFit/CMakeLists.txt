add_executable(postFit postFit.C)
target_link_libraries(postFit PRIVATE packFoamStatistics packFoamPostProcessing packFoamCase)
install(TARGETS postFit RUNTIME DESTINATION bin)
