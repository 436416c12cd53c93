# One library per stage; each folder's main header says what it owns.
add_subdirectory(base)
foreach(stage math script rexx scene octree sceneio texture image import render compiler)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
