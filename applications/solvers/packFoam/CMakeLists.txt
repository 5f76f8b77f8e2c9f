add_executable(packFoam packFoam.C)
target_link_libraries(packFoam PRIVATE packFoamIntegration packFoamCase packFoamIO packFoamGeometry)
install(TARGETS packFoam RUNTIME DESTINATION bin)
