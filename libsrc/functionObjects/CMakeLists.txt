# Run-time function objects (controlDict `functions`): sample the analysis classes and
# write postProcessing/<name>/<startTime>/<name>.dat.
add_library(packFoamFunctionObjects functionObject.C functionObjectList.C functionObjectTable.C postProcessTimes.C)
target_include_directories(packFoamFunctionObjects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamFunctionObjects PUBLIC packFoamAnalysis packFoamCase packFoamDictionary)
