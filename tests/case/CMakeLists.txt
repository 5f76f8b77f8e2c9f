# Case tests: the built initPack and packFoam run on tiny cases in temporary directories
# (made from the binarySettling tutorial with values edited); the tests read the written
# fields back with the lagrangian readers and check independent facts: bitwise restart,
# refusal of the paper's literal parameters, the stability guards, a size ratio 1/4 pile,
# bad input. The whole set runs in well under a minute on 2 cores.
packfoam_add_unit_test(packFoamCaseTests
  SOURCES restartTest.C literalParametersTest.C unstableRunTest.C sizeRatioPileTest.C badInputTest.C
  LIBS packFoamParticles)
target_compile_definitions(packFoamCaseTests PRIVATE
  PACKFOAM_EXE="$<TARGET_FILE:packFoam>"
  INITPACK_EXE="$<TARGET_FILE:initPack>")
add_dependencies(packFoamCaseTests packFoam initPack)

# packSweep (a bash script) on a tiny sweep: cases, entries, results table, resume, SLURM.
add_test(NAME packSweep.tinySweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packSweepTest.sh ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE_DIR:packFoam> $<TARGET_FILE_DIR:initPack> $<TARGET_FILE_DIR:packDict>)
set_tests_properties(packSweep.tinySweep PROPERTIES TIMEOUT 300)
# tutorials/paper: its sweep dictionaries expand, its template runs (tiny) with and without cohesion.
add_test(NAME paperTutorials.binaryPack
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paperTutorialsTest.sh ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE_DIR:packFoam> $<TARGET_FILE_DIR:initPack> $<TARGET_FILE_DIR:packDict>)
set_tests_properties(paperTutorials.binaryPack PROPERTIES TIMEOUT 300)
