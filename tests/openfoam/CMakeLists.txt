# OpenFOAM's own tools on packFoam's cases: foamDictionary on every tutorial dictionary,
# foamListTimes and foamToVTK on cases initPack and packFoam wrote (openfoamToolsTest.sh).
# Needs an OpenFOAM installation (Debian: apt-get install openfoam); skipped (exit 77)
# where none is found. Not part of Allwmake's dependencies or of CI.
add_test(NAME openfoam.toolsOpenCases
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoamToolsTest.sh ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE_DIR:packFoam> $<TARGET_FILE_DIR:initPack> $<TARGET_FILE_DIR:packDict>)
set_tests_properties(openfoam.toolsOpenCases PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS openfoam)
