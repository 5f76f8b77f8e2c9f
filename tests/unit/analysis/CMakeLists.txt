packfoam_add_unit_test(testAnalysis
  SOURCES testAnalysis.C
  LIBS packFoamAnalysis packFoamInteractions)
