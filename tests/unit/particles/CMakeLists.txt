packfoam_add_unit_test(particlesUnitTests
  SOURCES particleCloudTest.C lagrangianIOTest.C contactHistoryTest.C boxMeshTest.C
  LIBS packFoamParticles)
