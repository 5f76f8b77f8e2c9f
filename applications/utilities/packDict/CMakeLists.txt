add_executable(packDict packDict.C)
target_link_libraries(packDict PRIVATE packFoamCase)
install(TARGETS packDict RUNTIME DESTINATION bin)
