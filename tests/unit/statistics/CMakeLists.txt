packfoam_add_unit_test(testStatistics
  SOURCES testPlainTable.C testRealizationAverage.C testLinearFit.C testStretchedExponentialFit.C
          testRelativeAmplitude.C testRestitutionSeries.C testHeadOnCollision.C testPostFitData.C
  LIBS packFoamStatistics packFoamIntegration packFoamInteractions)
# restitutionCurve's collision runner (a header in the application) is under test too.
target_include_directories(testStatistics PRIVATE ${PROJECT_SOURCE_DIR}/applications/utilities/restitutionCurve)
