# The layer rule of doc/architecture.md: observers neither include nor link a solver kernel.
add_test(NAME architecture.observerLayers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkLayers.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/compile_commands.json)
add_test(NAME architecture.plantedBreachesAreCaught
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plantedBreaches.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.observerLayers architecture.plantedBreachesAreCaught PROPERTIES LABELS architecture)
