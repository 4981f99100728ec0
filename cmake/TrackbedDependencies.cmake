# Finds every third-party dependency (all Debian packages; see scripts/setup.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody 3.7 REQUIRED CONFIG)
# Every third-party include directory reaches trackbed's targets through an imported target,
# so as a system header directory (-isystem): Eigen's, Simbody's, Spectra's and CHOLMOD's
# headers are not warned about. One kind of warning escapes that: GCC reports -Warray-bounds
# where Simbody's inline code (SimTKcommon/internal/Vec.h:784, a Mat33's diagonal written as
# a Vec<3,double,4>) is inlined into ours, naming the header but judged at the inlining
# site. Code that uses Simbody's targets is compiled without -Warray-bounds for that reason,
# so that a first build shows trackbed's own warnings only.
foreach(simtk_target SimTKcommon SimTKmath SimTKsimbody)
  set_property(TARGET ${simtk_target} APPEND PROPERTY
    INTERFACE_COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
endforeach()
find_package(urdfdom REQUIRED CONFIG)
find_package(Spectra REQUIRED CONFIG)
find_package(Threads REQUIRED)

# CHOLMOD ships neither a CMake config nor a pkg-config file on Debian 12.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
if(NOT TARGET trackbed::cholmod)
  add_library(trackbed::cholmod INTERFACE IMPORTED)
  set_target_properties(trackbed::cholmod PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CHOLMOD_LIBRARY};${SUITESPARSECONFIG_LIBRARY}")
endif()

# TinyXML 1 (rail tags in URDF files), header-only toml11, CLI11, nlohmann-json.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
if(NOT TARGET trackbed::tinyxml)
  add_library(trackbed::tinyxml INTERFACE IMPORTED)
  set_target_properties(trackbed::tinyxml PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${TINYXML_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${TINYXML_LIBRARY}")
endif()
find_path(TOML11_INCLUDE_DIR toml.hpp REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

# HDF5's C library (libhdf5-dev), optional: a case's histories in one compressed file
# (output_format=hdf5 or both, framework/api/output_format.h). Without it trackbed writes CSV
# only and refuses the other formats with a message. FindHDF5 test-compiles a C program.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(HDF5 COMPONENTS C)
endif()
