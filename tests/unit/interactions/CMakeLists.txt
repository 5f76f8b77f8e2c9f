packfoam_add_unit_test(testInteractions
  SOURCES testRestitution.C testContactModels.C
  LIBS packFoamInteractions)
