packfoam_add_unit_test(testIntegration
  SOURCES testCollisions.C testFriction.C testConservation.C testReproducibility.C testAdvisor.C testContactPass.C testThreadChooser.C
  LIBS packFoamIntegration)
