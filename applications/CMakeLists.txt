# Every application folder with a CMakeLists.txt is built and installed into platforms/bin.
file(GLOB _appDirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/solvers/* ${CMAKE_CURRENT_SOURCE_DIR}/utilities/*)
foreach(dir ${_appDirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
