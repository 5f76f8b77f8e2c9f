# Unit tests of libsrc/case (argList, Time, time names, atomic time directories) and of
# the packDict utility.
add_executable(timeDirKillHelper timeDirKillHelper.C)
target_link_libraries(timeDirKillHelper PRIVATE packFoamCase)

packfoam_add_unit_test(caseUnitTests
  SOURCES testArgList.C testTimeNames.C testTime.C testKill.C testPackDict.C testRemainingTime.C
  LIBS packFoamCase)
target_compile_definitions(caseUnitTests PRIVATE
  TIMEDIR_KILL_HELPER="$<TARGET_FILE:timeDirKillHelper>"
  PACKDICT_EXE="$<TARGET_FILE:packDict>")
add_dependencies(caseUnitTests timeDirKillHelper packDict)

# bin/tools/RunFunctions and CleanFunctions, as a tutorial's Allrun/Allclean use them.
add_test(NAME RunFunctions.runApplicationAndCleanCase
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testRunFunctions.sh ${PROJECT_SOURCE_DIR})
