# The test reads the output back with VTK's own readers, so it links VTK itself.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOXMLParser)
packfoam_add_unit_test(ioUnitTests SOURCES vtkCloudWriterTest.C
  LIBS packFoamIO ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS ioUnitTests MODULES ${VTK_LIBRARIES})
