packfoam_add_unit_test(testStatistics
  SOURCES testPlainTable.C testRealizationAverage.C testLinearFit.C testStretchedExponentialFit.C
          testRelativeAmplitude.C testRestitutionSeries.C testHeadOnCollision.C testPostFitData.C
  LIBS packFoamStatistics packFoamIntegration packFoamInteractions)
