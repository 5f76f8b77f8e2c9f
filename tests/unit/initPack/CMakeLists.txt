packfoam_add_unit_test(initPackTests
  SOURCES initPackTest.C paperCasesTest.C
  LIBS initPackLib packFoamParticles)
# The case tests run the executable itself (exit codes, files written or not).
add_dependencies(initPackTests initPack)
target_compile_definitions(initPackTests PRIVATE INITPACK_EXE="$<TARGET_FILE:initPack>")
