# packFoamCase: command line (argList), run frame (runApplication), Time (controlDict,
# write control, time names and directories, atomic time-directory writes), log lines.
add_library(packFoamCase argList.C application.C timeNames.C TimeDirWriter.C Time.C gravity.C)
target_include_directories(packFoamCase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamCase PUBLIC packFoamDictionary)
