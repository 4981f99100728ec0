# trackbed_track: see the header comment of each file in this folder.
file(GLOB track_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(trackbed_track STATIC ${track_SOURCES})
target_include_directories(trackbed_track PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/trackbed>)
target_link_libraries(trackbed_track PUBLIC trackbed_common Eigen3::Eigen)
target_compile_options(trackbed_track PRIVATE -Wall -Wextra)
target_link_libraries(trackbed_track PUBLIC trackbed::cholmod Spectra::Spectra)
