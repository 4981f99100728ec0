# trackbed_contact: see the header comment of each file in this folder.
file(GLOB contact_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(trackbed_contact STATIC ${contact_SOURCES})
target_include_directories(trackbed_contact PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/trackbed>)
target_link_libraries(trackbed_contact PUBLIC trackbed_common Eigen3::Eigen)
target_compile_options(trackbed_contact PRIVATE -Wall -Wextra)
