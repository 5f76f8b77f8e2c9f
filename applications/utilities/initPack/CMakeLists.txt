# initPack: the initial packing (random sequential addition) -> time 0 of a case.
# initPackLib holds the recipe (read settings, pack, report) so the unit tests run it.
add_library(initPackLib STATIC initPackCase.C)
target_include_directories(initPackLib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(initPackLib PUBLIC packFoamInsertion packFoamParticles)

add_executable(initPack initPack.C)
target_link_libraries(initPack PRIVATE initPackLib packFoamCase packFoamIO)
install(TARGETS initPack RUNTIME DESTINATION bin)
