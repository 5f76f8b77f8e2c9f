packfoam_add_unit_test(testDictionary
  SOURCES testTokens.C testDictionarySyntax.C testDictionaryErrors.C testUnits.C
          testDictionaryWrite.C testSelection.C testOpenFOAMStyle.C testDictionaryRobustness.C
          testOpenFOAMWords.C
  LIBS packFoamDictionary)

# The libFuzzer targets (tests/fuzz), 20 s each, label fuzz. runFuzz.sh compiles only the
# core, dictionary and list-file sources into the fuzz binaries, with clang, in <build>/fuzz
# (the project itself need not be built with clang); where clang has no libFuzzer the test
# is skipped (exit 77).
foreach(_t Dictionary Lagrangian)
  add_test(NAME fuzz.fuzz${_t}
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fuzz/runFuzz.sh -ctest -build ${CMAKE_BINARY_DIR}/fuzz
            20 fuzz${_t})
  set_tests_properties(fuzz.fuzz${_t} PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 900
    RESOURCE_LOCK packFoamFuzzBuild)
endforeach()
