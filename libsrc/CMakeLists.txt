# One library target per concern; dependencies point one way (doc/architecture.md):
# core <- dictionary <- case <- particles/geometry <- ... ; CGAL lives in its own small target.
# Every folder here with a CMakeLists.txt is a concern (targets may be named before they are
# defined: CMake resolves links at generate time). Developers may restrict the build with
# -DPACKFOAM_CONCERNS="core;dictionary" while other folders are being written.
file(GLOB _concerns LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_concerns})
  get_filename_component(_name ${dir} NAME)
  if(PACKFOAM_CONCERNS AND NOT _name IN_LIST PACKFOAM_CONCERNS)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
