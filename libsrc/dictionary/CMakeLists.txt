add_library(packFoamDictionary token.C dimensions.C dictionary.C dictionaryParser.C
  readValues.C)
target_include_directories(packFoamDictionary PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamDictionary PUBLIC packFoamCore)
target_compile_definitions(packFoamDictionary PRIVATE PACKFOAM_ETC_DIR="${PACKFOAM_ETC_DIR}")
