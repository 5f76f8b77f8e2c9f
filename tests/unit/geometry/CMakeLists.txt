packfoam_add_unit_test(geometryTests
  SOURCES sphereBoxVolumeTest.C boxTest.C insertionTest.C solidFractionTest.C
  LIBS packFoamInsertion)
