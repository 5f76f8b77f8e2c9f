packfoam_add_unit_test(distributionTests
  SOURCES sizeDistributionTest.C randomTest.C
  LIBS packFoamDistributions GSL::gsl GSL::gslcblas)
