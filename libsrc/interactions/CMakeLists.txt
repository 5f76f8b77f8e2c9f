# Contact force models (one file each) and the pair kernel that combines them.
add_library(packFoamInteractions pairMaterial.C restitution.C
  normal/hertzViscoelastic.C tangential/mindlinDeresiewicz.C rolling/rollingModels.C wallContacts.C interactionProperties.C
  cohesion/lennardJonesGap.C)
target_include_directories(packFoamInteractions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/normal ${CMAKE_CURRENT_SOURCE_DIR}/tangential
  ${CMAKE_CURRENT_SOURCE_DIR}/rolling ${CMAKE_CURRENT_SOURCE_DIR}/cohesion)
target_link_libraries(packFoamInteractions PUBLIC packFoamNeighbours packFoamDictionary GSL::gsl)
