# DUSTAGG: LAMMPS plugin for the contact mechanics of micron-sized dust aggregates.
#
#   cmake -S . -B build -D LAMMPS_SOURCE_DIR=<lammps>/src -D LAMMPS_LIBRARY=<path>/liblammps.so
#
# LAMMPS_SOURCE_DIR: the src/ folder of the LAMMPS tree the plugin loads into (headers must match that build).
# LAMMPS_LIBRARY   : that LAMMPS's shared library, or LAMMPS_DIR: its install prefix or build folder.
# scripts/build.sh fills both from the cached Debian-source build (scripts/build_lammps.sh).
cmake_minimum_required(VERSION 3.16)
project(DUSTAGG VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "src/ folder of the LAMMPS tree")
set(LAMMPS_DIR "" CACHE PATH "install prefix or build folder of that LAMMPS")
option(DUSTAGG_BUILD_TESTS "build the GoogleTest suites" ON)

if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammps.h")
  message(FATAL_ERROR "Set LAMMPS_SOURCE_DIR to the src/ folder of a LAMMPS tree (no lammps.h in '${LAMMPS_SOURCE_DIR}')")
endif()
if(NOT LAMMPS_LIBRARY)
  find_library(LAMMPS_LIBRARY NAMES lammps lammps_mpi
               HINTS "${LAMMPS_DIR}" PATH_SUFFIXES lib lib64 NO_DEFAULT_PATH)
endif()
if(NOT LAMMPS_LIBRARY)
  message(FATAL_ERROR "Set LAMMPS_LIBRARY (liblammps.so) or LAMMPS_DIR (its install prefix or build folder)")
endif()

# MPI as that LAMMPS was built: Open MPI, or the serial STUBS of a LAMMPS built with -D BUILD_MPI=off
option(DUSTAGG_SERIAL_STUBS "build against a serial LAMMPS (its src/STUBS/mpi.h)" OFF)
add_library(lammps_headers INTERFACE)
if(DUSTAGG_SERIAL_STUBS)
  target_include_directories(lammps_headers INTERFACE "${LAMMPS_SOURCE_DIR}/STUBS")
else()
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)
endif()

# Headers of that LAMMPS (and of its bundled fmt); settings that must match the LAMMPS build.
target_include_directories(lammps_headers INTERFACE "${LAMMPS_SOURCE_DIR}")
target_compile_definitions(lammps_headers INTERFACE LAMMPS_SMALLBIG)

# The device-agnostic contact core: header only, no LAMMPS.
add_library(dustagg_core INTERFACE)
target_include_directories(dustagg_core INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/src/DUSTAGG")

set(DUSTAGG_SOURCES
  src/DUSTAGG/dust_material.cpp
  src/DUSTAGG/pair_dust_jkr.cpp
  src/DUSTAGG/pair_dust_jkr_checks.cpp
  src/DUSTAGG/fix_dust_book.cpp
  src/DUSTAGG/fix_dust_last_force.cpp
  src/DUSTAGG/fix_dust_orient.cpp
  src/DUSTAGG/fix_wall_dust.cpp
  src/DUSTAGG/compute_dust_energy.cpp
  src/DUSTAGG/compute_dust_scales.cpp
  src/DUSTAGG/pair_dust_jkr_scales.cpp
  src/DUSTAGG/pair_dust_jkr_shadow.cpp
  src/DUSTAGG/dust_contact_graph.cpp
  src/DUSTAGG/compute_dust_aggregate.cpp
  src/DUSTAGG/compute_dust_fragment_atom.cpp
  src/DUSTAGG/dust_aggregate_build.cpp
  src/DUSTAGG/dust_aggregate_relax.cpp
  src/DUSTAGG/dust_aggregate.cpp)

# the styles compile once (an object library) for the plugin and the test variants of its load-time check
add_library(dustagg_objects OBJECT ${DUSTAGG_SOURCES})
target_link_libraries(dustagg_objects PRIVATE dustagg_core lammps_headers)
target_compile_options(dustagg_objects PRIVATE -Wall -Wextra -Wno-unused-parameter)
add_library(dustaggplugin MODULE src/dustaggplugin.cpp $<TARGET_OBJECTS:dustagg_objects>)
target_link_libraries(dustaggplugin PRIVATE dustagg_core lammps_headers)
target_compile_options(dustaggplugin PRIVATE -Wall -Wextra -Wno-unused-parameter)
# sqrt inline (no errno branch to a library call); the plugin never reads errno of math functions.  On the object
# library too: the styles (the contact loop) compile there.  GCC: no straight-line (SLP) vectorization, which packs
# the core's 3-vector arithmetic into pairs with shuffles that cost more than they save (bench/cost/core_bench.cpp:
# the full contact model and the rotation step 20-30 % slower with it); the results are the same (no FMA either way)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(dustagg_objects PRIVATE -fno-math-errno)
  target_compile_options(dustaggplugin PRIVATE -fno-math-errno)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(dustagg_objects PRIVATE -fno-tree-slp-vectorize)
  target_compile_options(dustaggplugin PRIVATE -fno-tree-slp-vectorize)
endif()
set_target_properties(dustaggplugin PROPERTIES PREFIX "" SUFFIX ".so"
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# symbols resolve from the lmp executable or liblammps.so that loads the plugin
if(APPLE)
  set_target_properties(dustaggplugin PROPERTIES LINK_FLAGS "-Wl,-undefined,dynamic_lookup")
endif()

# Kokkos variants (kokkos/): only against a LAMMPS built with KOKKOS, whose build folder holds the generated Kokkos
# headers.  The plugin takes Kokkos' headers and flags only; the Kokkos runtime is the one inside liblammps.
option(DUSTAGG_KOKKOS "build the Kokkos styles (needs LAMMPS_BUILD_DIR of a LAMMPS built with KOKKOS)" OFF)
if(DUSTAGG_KOKKOS)
  set(LAMMPS_BUILD_DIR "" CACHE PATH "build folder of the KOKKOS-enabled LAMMPS")
  get_filename_component(_lmp_root "${LAMMPS_SOURCE_DIR}/.." ABSOLUTE)
  if(NOT EXISTS "${LAMMPS_BUILD_DIR}/lib/kokkos/KokkosCore_config.h")
    message(FATAL_ERROR "DUSTAGG_KOKKOS: no KokkosCore_config.h under LAMMPS_BUILD_DIR=${LAMMPS_BUILD_DIR}/lib/kokkos")
  endif()
  set(_kk_inc "${CMAKE_CURRENT_SOURCE_DIR}/kokkos" "${LAMMPS_SOURCE_DIR}/KOKKOS" "${LAMMPS_BUILD_DIR}/lib/kokkos"
      "${LAMMPS_BUILD_DIR}/styles")
  foreach(_sub core containers algorithms simd)
    list(APPEND _kk_inc "${LAMMPS_BUILD_DIR}/lib/kokkos/${_sub}/src" "${_lmp_root}/lib/kokkos/${_sub}/src")
  endforeach()
  list(APPEND _kk_inc "${_lmp_root}/lib/kokkos/tpls/desul/include" "${_lmp_root}/lib/kokkos/tpls/mdspan/include")
  target_include_directories(lammps_headers INTERFACE ${_kk_inc})
  target_compile_definitions(lammps_headers INTERFACE LMP_KOKKOS)
  option(DUSTAGG_KOKKOS_OPENMP "the Kokkos of that LAMMPS has the OpenMP backend" ON)
  if(DUSTAGG_KOKKOS_OPENMP)
    find_package(OpenMP REQUIRED COMPONENTS CXX)
    target_link_libraries(lammps_headers INTERFACE OpenMP::OpenMP_CXX)
  endif()
  target_sources(dustaggplugin PRIVATE kokkos/pair_dust_jkr_kokkos.cpp kokkos/fix_dust_orient_kokkos.cpp
                                       kokkos/fix_wall_dust_kokkos.cpp)
  # the kernels, one file per normal x damping x rolling law of the registry and style, so that they compile in
  # parallel; the laws are read from the X(...) lines of src/DUSTAGG/dust_core_registry.h
  set(_reg "${CMAKE_CURRENT_SOURCE_DIR}/src/DUSTAGG/dust_core_registry.h")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_reg}")
  file(READ "${_reg}" _reg_text)
  foreach(_kind Normal Damping Rolling)
    string(REGEX MATCHALL "\n  X\\(${_kind}[A-Za-z0-9_]*," _lines "${_reg_text}")
    set(_laws_${_kind} "")
    foreach(_l IN LISTS _lines)
      string(REGEX REPLACE "^\n  X\\((${_kind}[A-Za-z0-9_]*),$" "\\1" _name "${_l}")
      list(APPEND _laws_${_kind} "${_name}")
    endforeach()
    if(NOT _laws_${_kind})
      message(FATAL_ERROR "DUSTAGG_KOKKOS: no ${_kind} law found in ${_reg}")
    endif()
  endforeach()
  foreach(_n IN LISTS _laws_Normal)
    foreach(_d IN LISTS _laws_Damping)
      foreach(_r IN LISTS _laws_Rolling)
        foreach(_s pair_dust_jkr fix_wall_dust)
          set(_f "${CMAKE_BINARY_DIR}/kokkos_inst/${_s}_kokkos_${_n}_${_d}_${_r}.cpp")
          set(_text "#define DUSTAGG_KK_NORMAL ${_n}\n#define DUSTAGG_KK_DAMPING ${_d}\n#define DUSTAGG_KK_ROLLING ${_r}\n#include \"${_s}_kokkos_impl.h\"\n")
          if(EXISTS "${_f}")
            file(READ "${_f}" _old)
          else()
            set(_old "")
          endif()
          if(NOT _old STREQUAL _text)
            file(WRITE "${_f}" "${_text}")
          endif()
          target_sources(dustaggplugin PRIVATE "${_f}")
        endforeach()
      endforeach()
    endforeach()
  endforeach()
  target_compile_definitions(dustaggplugin PRIVATE DUSTAGG_KOKKOS)
  option(DUSTAGG_KOKKOS_HOST_VARIANTS "with a GPU Kokkos: also build the /kk/host variants" ON)
  if(NOT DUSTAGG_KOKKOS_HOST_VARIANTS)
    target_compile_definitions(dustaggplugin PRIVATE DUSTAGG_KK_NO_HOST_VARIANTS)
  endif()
endif()

# cmake --install build --prefix P: P/lib/dustagg/plugins/dustaggplugin.so (a folder for LAMMPS_PLUGIN_PATH, whose
# *plugin.so files LAMMPS loads at start), P/share/dustagg/potentials/ (for LAMMPS_POTENTIALS) and
# P/share/dustagg/dustagg-env.sh, which sets both when sourced.
include(GNUInstallDirs)
set(DUSTAGG_INSTALL_PLUGINDIR "${CMAKE_INSTALL_LIBDIR}/dustagg/plugins" CACHE STRING "plugin folder below the prefix")
set(DUSTAGG_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/dustagg" CACHE STRING "data folder below the prefix")
install(TARGETS dustaggplugin LIBRARY DESTINATION "${DUSTAGG_INSTALL_PLUGINDIR}")
install(DIRECTORY potentials/ DESTINATION "${DUSTAGG_INSTALL_DATADIR}/potentials" FILES_MATCHING PATTERN "*.materials")
file(RELATIVE_PATH DUSTAGG_ENV_UP "/p/${DUSTAGG_INSTALL_DATADIR}" "/p")
configure_file(cmake/dustagg-env.sh.in "${CMAKE_BINARY_DIR}/dustagg-env.sh" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/dustagg-env.sh" DESTINATION "${DUSTAGG_INSTALL_DATADIR}")

if(DUSTAGG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
