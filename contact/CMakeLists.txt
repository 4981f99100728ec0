# trackbed_contact: see the header comment of each file in this folder.
file(GLOB contact_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
trackbed_add_library(trackbed_contact ${contact_SOURCES})
target_link_libraries(trackbed_contact PUBLIC trackbed_common Eigen3::Eigen)
