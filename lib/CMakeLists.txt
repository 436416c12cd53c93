# One library per stage; each folder's main header says what it owns.
add_subdirectory(base)
foreach(stage math script rexx texture image import scene octree lower sceneio render compiler)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
