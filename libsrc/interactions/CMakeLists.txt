# Contact force models (one folder each: normal/<model>, tangential/<model>, rolling/<model>),
# the pair kernel that combines them, and cohesion. A model's folder is found here by itself:
# adding one touches no build file.
file(GLOB _modelSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/normal/*/*.C
  ${CMAKE_CURRENT_SOURCE_DIR}/tangential/*/*.C ${CMAKE_CURRENT_SOURCE_DIR}/rolling/*/*.C
  ${CMAKE_CURRENT_SOURCE_DIR}/rolling/*.C)
file(GLOB _modelDirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/normal/*
  ${CMAKE_CURRENT_SOURCE_DIR}/tangential/* ${CMAKE_CURRENT_SOURCE_DIR}/rolling/*)
list(FILTER _modelDirs EXCLUDE REGEX "\\.[CH]$")
add_library(packFoamInteractions pairMaterial.C restitution.C subModel.C wallContacts.C interactionProperties.C
  cohesion/lennardJonesGap.C ${_modelSources})
target_include_directories(packFoamInteractions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${_modelDirs}
  ${CMAKE_CURRENT_SOURCE_DIR}/cohesion)
target_link_libraries(packFoamInteractions PUBLIC packFoamNeighbours packFoamDictionary GSL::gsl)
