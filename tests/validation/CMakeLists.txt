# Validation tests (label validation): against closed-form solutions, a reference FE code and
# the full-order model. One subfolder per part of the physics, each with its own CMakeLists.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/track/CMakeLists.txt)
  add_subdirectory(track)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/coupled/CMakeLists.txt)
  add_subdirectory(coupled)
endif()
