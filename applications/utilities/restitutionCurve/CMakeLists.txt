add_executable(restitutionCurve restitutionCurve.C)
target_link_libraries(restitutionCurve PRIVATE packFoamStatistics packFoamPostProcessing packFoamIntegration
                      packFoamInteractions packFoamCase)
install(TARGETS restitutionCurve RUNTIME DESTINATION bin)
