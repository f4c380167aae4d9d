cmake_minimum_required(VERSION 3.20)
project(yieldtrack VERSION 0.1.0 LANGUAGES CXX)

# yieldtrack: planning and certifying yield references for age-structured
# chemostats. One library per source folder; data flows one way:
#   model -> {tracker, planner} -> identify -> io -> report -> cli
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(YIELDTRACK_WERROR "Treat warnings as errors" OFF)
option(YIELDTRACK_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(YIELDTRACK_BUILD_TESTS "Build the tests" ON)
option(YIELDTRACK_BUILD_BENCH "Build the benchmarks" ON)
option(YIELDTRACK_PCH "Precompile the heavy third-party headers (faster builds)" ON)
option(YIELDTRACK_TSAN "Build with ThreadSanitizer (CI builds only the concurrency tests so)" OFF)
option(YIELDTRACK_UNITY_BUILD
       "Compile each target's sources in batches of 8 (a clean build takes about half the time)" OFF)
if(YIELDTRACK_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# Precompiled third-party headers for a target (no effect on the code).
function(yieldtrack_precompile target)
  if(YIELDTRACK_PCH)
    target_precompile_headers(${target} PRIVATE <string> <vector> <memory> <functional>
                              <Eigen/Dense> ${ARGN})
  endif()
endfunction()

add_compile_options(-Wall -Wextra)
# The functions analyze-model, verify-tracking, plan-reference and certify run
# (cli/hot_text.ld, written by scripts/order-text) go first into the program's
# .text: a command faults in about 15 blocks of code instead of 35
# (docs/performance.md). Each function gets a section of its own; the linker
# script is the linker's own, as it prints it for a program linked like ours,
# with the list included at the start of .text; a linker whose script has no
# such place links without it.
option(YIELDTRACK_HOT_TEXT
       "Group the code the common commands run in the yieldtrack program (cli/hot_text.ld)" ON)
if(YIELDTRACK_HOT_TEXT)
  add_compile_options(-ffunction-sections)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/empty_main.cpp "int main() { return 0; }\n")
  execute_process(
    COMMAND ${CMAKE_CXX_COMPILER} ${CMAKE_CURRENT_BINARY_DIR}/empty_main.cpp
            -o ${CMAKE_CURRENT_BINARY_DIR}/empty_main -Wl,--verbose
    OUTPUT_VARIABLE linker_verbose ERROR_QUIET RESULT_VARIABLE linker_result)
  string(REGEX MATCH "\n=+\n(.*)\n=+\n" linker_script "${linker_verbose}")
  set(linker_script "${CMAKE_MATCH_1}")
  set(text_start "*(.text.unlikely .text.*_unlikely .text.unlikely.*)")
  string(FIND "${linker_script}" "${text_start}" text_position)
  if(linker_result EQUAL 0 AND text_position GREATER 0)
    string(REPLACE "${text_start}"
                   "INCLUDE \"${CMAKE_CURRENT_SOURCE_DIR}/cli/hot_text.ld\"\n    ${text_start}"
                   linker_script "${linker_script}")
    set(yieldtrack_text_script ${CMAKE_CURRENT_BINARY_DIR}/yieldtrack_text.ld)
    file(WRITE ${yieldtrack_text_script} "${linker_script}\n")
  else()
    message(STATUS "yieldtrack: the linker's script has no .text rule to extend; "
                   "the program links without cli/hot_text.ld")
  endif()
endif()
if(YIELDTRACK_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 at -O3 reports -Warray-bounds, -Wstringop-overflow, -Wstringop-overread and -Wrestrict on
# std::string copies that cannot overflow (false positives of that compiler;
# which files they hit changes with inlining, PCH and unity batches). The
# checks stay on in the -O1 sanitizer builds and with every other compiler.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options($<$<CONFIG:Release>:-Wno-array-bounds>
                      $<$<CONFIG:Release>:-Wno-stringop-overflow>
                      $<$<CONFIG:Release>:-Wno-stringop-overread> $<$<CONFIG:Release>:-Wno-restrict>)
endif()
if(YIELDTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(YIELDTRACK_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(muparser REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt 9 REQUIRED)  # header-only: the shortest digits of the JSON numbers
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)

include(GNUInstallDirs)

# A library made of every .cpp in a source folder. Its public headers live in
# include/yieldtrack/<folder>/ and are included everywhere as
# <yieldtrack/<folder>/name.h>; headers private to a folder stay beside its
# sources and are included as "folder/name.h" from the project root.
# Files named in ARGN (relative to the folder) are left out (they go into a module).
function(yieldtrack_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  foreach(excluded ${ARGN})
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/${excluded})
  endforeach()
  add_library(${name} ${sources})
  add_library(yieldtrack::${name} ALIAS ${name})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

yieldtrack_library(yieldtrack_model model)
target_link_libraries(yieldtrack_model PUBLIC Eigen3::Eigen ${CMAKE_DL_LIBS}
                      PRIVATE muparser::muparser Boost::headers)

# Ipopt (with MUMPS, BLAS, LAPACK) and PLplot live in modules opened at first
# use (include/yieldtrack/model/module_loader.h): a command that neither plans
# nor plots does not load them at start-up.
set(yieldtrack_module_dir ${CMAKE_INSTALL_LIBDIR}/yieldtrack)
file(RELATIVE_PATH yieldtrack_module_relative ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${yieldtrack_module_dir})
set_source_files_properties(model/module_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "YIELDTRACK_MODULE_RELATIVE_DIR=\"${yieldtrack_module_relative}\";YIELDTRACK_MODULE_INSTALL_DIR=\"${CMAKE_INSTALL_PREFIX}/${yieldtrack_module_dir}\";YIELDTRACK_MODULE_BUILD_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\"")
function(yieldtrack_module name)
  add_library(${name} MODULE ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                             ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${name} PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
endfunction()
yieldtrack_module(yieldtrack_ipopt planner/ipopt_adapter.cpp planner/ipopt_module.cpp)
# The Ipopt module holds Ipopt, MUMPS, SCOTCH, LAPACK, BLAS and its own hidden
# copy of libstdc++, linked from their archives: opening it loads two shared
# libraries (libgfortran and libquadmath; Debian's libgfortran.a uses
# local-exec thread-local storage) instead of thirteen. libstdc++ must be static
# because libipopt.a refers to libstdc++'s stream vtables directly. The archives
# come with coinor-libipopt-dev, libmumps-seq-dev, liblapack-dev, libblas-dev and
# libscotch-dev; if one is missing the module links the shared libraries.
option(YIELDTRACK_STATIC_IPOPT
       "Link Ipopt and its numerical libraries into libyieldtrack_ipopt.so from their archives" ON)
set(yieldtrack_ipopt_archives)
if(YIELDTRACK_STATIC_IPOPT)
  foreach(archive ipopt dmumps_seq mumps_common_seq pord_seq mpiseq_seq esmumps scotch scotcherr
                  lapack_pic blas)
    # PATH_SUFFIXES blas: libblas-dev's reference BLAS (<libdir>/blas/libblas.a). Where ATLAS
    # is installed (libceres-dev depends on it) <libdir>/libblas.a is ATLAS's, which needs libatlas.
    find_library(yieldtrack_archive_${archive} NAMES lib${archive}.a HINTS ${IPOPT_LIBRARY_DIRS}
                 PATH_SUFFIXES blas)
    if(NOT yieldtrack_archive_${archive})
      message(STATUS "yieldtrack: lib${archive}.a not found, the Ipopt module links the shared Ipopt")
      set(yieldtrack_ipopt_archives)
      break()
    endif()
    list(APPEND yieldtrack_ipopt_archives ${yieldtrack_archive_${archive}})
  endforeach()
endif()
if(yieldtrack_ipopt_archives)
  target_include_directories(yieldtrack_ipopt SYSTEM PRIVATE ${IPOPT_INCLUDE_DIRS})
  target_compile_options(yieldtrack_ipopt PRIVATE ${IPOPT_CFLAGS_OTHER})
  # Small KKT systems are factorised dense (planner/dense_kkt.h): Ipopt's calls
  # of MUMPS's entry point dmumps_c go to planner/dense_kkt.cpp first; Ipopt's
  # CPU and system clocks avoid getrusage (planner/ipopt_clocks.cpp).
  target_sources(yieldtrack_ipopt PRIVATE planner/dense_kkt.cpp planner/symmetric_ldlt.cpp
                 planner/ipopt_clocks.cpp)
  target_compile_definitions(yieldtrack_ipopt PRIVATE YIELDTRACK_DENSE_KKT)
  target_link_options(yieldtrack_ipopt PRIVATE -static-libstdc++ -Wl,--as-needed -Wl,--gc-sections
                      -Wl,--wrap=dmumps_c -Wl,--wrap=_ZN5Ipopt7CpuTimeEv
                      -Wl,--wrap=_ZN5Ipopt7SysTimeEv)
  target_link_libraries(yieldtrack_ipopt PRIVATE yieldtrack_model ${yieldtrack_ipopt_archives}
                        gfortran quadmath m)
  set(yieldtrack_ipopt_static ON)
else()
  target_link_libraries(yieldtrack_ipopt PRIVATE yieldtrack_model PkgConfig::IPOPT)
  set(yieldtrack_ipopt_static OFF)
endif()
message(STATUS "yieldtrack: Ipopt linked into its module from archives: ${yieldtrack_ipopt_static}")
yieldtrack_module(yieldtrack_plplot report/plot.cpp report/plot_module.cpp)
target_link_libraries(yieldtrack_plplot PRIVATE yieldtrack_model PkgConfig::PLPLOT)

yieldtrack_library(yieldtrack_tracker tracker)
# NLopt is opened at its first use, not linked (tracker/nlopt_library.cpp).
target_link_libraries(yieldtrack_tracker PUBLIC yieldtrack_model PRIVATE Boost::headers)
target_include_directories(yieldtrack_tracker SYSTEM PRIVATE
                           $<TARGET_PROPERTY:NLopt::nlopt,INTERFACE_INCLUDE_DIRECTORIES>)
set_source_files_properties(tracker/nlopt_library.cpp PROPERTIES COMPILE_DEFINITIONS
  "YIELDTRACK_NLOPT_SONAME=\"$<TARGET_SONAME_FILE_NAME:NLopt::nlopt>\"")

yieldtrack_library(yieldtrack_planner planner ipopt_adapter.cpp ipopt_module.cpp dense_kkt.cpp
                  ipopt_clocks.cpp)
target_link_libraries(yieldtrack_planner PUBLIC yieldtrack_model)
add_dependencies(yieldtrack_planner yieldtrack_ipopt)

yieldtrack_precompile(yieldtrack_model)
yieldtrack_precompile(yieldtrack_tracker)
yieldtrack_precompile(yieldtrack_planner)

# Identification (yieldtrack fit, design-experiment): the model's constants
# from reactor logs by bounded least squares (Ceres Solver: libceres-dev), on
# the exact plant's free output. Above model/ and tracker/, below io/. Ceres
# (with glog, gflags, SuiteSparse, BLAS, LAPACK) is linked only into the module
# libyieldtrack_ceres.so, opened at the first fit (identify/least_squares_loader.cpp).
find_package(Ceres REQUIRED)
yieldtrack_library(yieldtrack_identify identify least_squares.cpp ceres_module.cpp)
target_link_libraries(yieldtrack_identify PUBLIC yieldtrack_tracker PRIVATE Boost::headers)
yieldtrack_precompile(yieldtrack_identify)
yieldtrack_module(yieldtrack_ceres identify/least_squares.cpp identify/ceres_module.cpp)
target_link_libraries(yieldtrack_ceres PRIVATE Ceres::ceres Eigen3::Eigen)
add_dependencies(yieldtrack_identify yieldtrack_ceres)
yieldtrack_library(yieldtrack_io io)
target_link_libraries(yieldtrack_io PUBLIC yieldtrack_model yieldtrack_tracker yieldtrack_planner
                      yieldtrack_identify nlohmann_json::nlohmann_json)
target_link_libraries(yieldtrack_io PRIVATE $<BUILD_INTERFACE:fmt::fmt-header-only>)

yieldtrack_precompile(yieldtrack_io <nlohmann/json.hpp>)
yieldtrack_library(yieldtrack_report report plot.cpp plot_module.cpp)
target_link_libraries(yieldtrack_report PUBLIC yieldtrack_io)
add_dependencies(yieldtrack_report yieldtrack_plplot)
yieldtrack_precompile(yieldtrack_report <nlohmann/json.hpp>)

# Design studies (yieldtrack sweep): SQLite journal; MPI (study/mpi/) whenever
# an MPI is found (Open MPI: libopenmpi-dev), otherwise a one-process stand-in
# that refuses to run under mpirun. -DYIELDTRACK_MPI=OFF builds without MPI.
# MPI itself is linked only into the module libyieldtrack_mpi.so, opened by a
# process that an MPI launcher started (study/mpi/mpi_module.h).
find_package(SQLite3 REQUIRED)
option(YIELDTRACK_MPI "Build the sweep with MPI when MPI is found (OFF: never)" ON)
if(YIELDTRACK_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (no MPI-2 C++ bindings)
  find_package(MPI COMPONENTS CXX)
endif()
# SQLite is linked only into the module libyieldtrack_sqlite.so, opened when a
# sweep opens its journal (study/sqlite_module.h): the other commands start
# without it.
yieldtrack_library(yieldtrack_study study sqlite_module.cpp)
target_link_libraries(yieldtrack_study PUBLIC yieldtrack_report PRIVATE Boost::headers)
target_include_directories(yieldtrack_study PRIVATE ${SQLite3_INCLUDE_DIRS})
yieldtrack_module(yieldtrack_sqlite study/sqlite_module.cpp)
target_link_libraries(yieldtrack_sqlite PRIVATE SQLite::SQLite3)
add_dependencies(yieldtrack_study yieldtrack_sqlite)
target_sources(yieldtrack_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/launcher.cpp)
if(MPI_CXX_FOUND)
  target_sources(yieldtrack_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/mpi_session.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/mpi_distribution.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/mpi_loader.cpp)
  yieldtrack_module(yieldtrack_mpi study/mpi/mpi_module.cpp)
  target_link_libraries(yieldtrack_mpi PRIVATE MPI::MPI_CXX)
  add_dependencies(yieldtrack_study yieldtrack_mpi)
  set(YIELDTRACK_HAVE_MPI ON)
else()
  target_sources(yieldtrack_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/no_mpi.cpp)
  set(YIELDTRACK_HAVE_MPI OFF)
endif()
message(STATUS "yieldtrack: sweep with MPI: ${YIELDTRACK_HAVE_MPI}")
yieldtrack_precompile(yieldtrack_study <nlohmann/json.hpp>)

# The umbrella target users link: yieldtrack::yieldtrack.
add_library(yieldtrack INTERFACE)
add_library(yieldtrack::yieldtrack ALIAS yieldtrack)
target_link_libraries(yieldtrack INTERFACE yieldtrack_model yieldtrack_tracker yieldtrack_planner
                      yieldtrack_identify yieldtrack_io yieldtrack_report yieldtrack_study)

# The Python module (python/): ON when pybind11 and a Python 3 with numpy are found.
# The interpreter is the first python3 on PATH that imports numpy (or -DPython3_EXECUTABLE).
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(yieldtrack_path_python3 NAMES python3)
  foreach(candidate ${yieldtrack_path_python3} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE numpy_missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(numpy_missing EQUAL 0)
      set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "Python 3 for the yieldtrack module")
      break()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  set(yieldtrack_python_default ON)
else()
  set(yieldtrack_python_default OFF)
endif()
option(YIELDTRACK_PYTHON "Build the Python module (python/)" ${yieldtrack_python_default})

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(yieldtrack_cli ${cli_sources})
yieldtrack_precompile(yieldtrack_cli <CLI/CLI.hpp> <nlohmann/json.hpp>)
set_target_properties(yieldtrack_cli PROPERTIES OUTPUT_NAME yieldtrack)
target_link_libraries(yieldtrack_cli PRIVATE yieldtrack CLI11::CLI11)
target_include_directories(yieldtrack_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(yieldtrack_cli PRIVATE YIELDTRACK_VERSION="${PROJECT_VERSION}")
# Links TARGET (the program, the floor) with the script of YIELDTRACK_HOT_TEXT.
function(yieldtrack_hot_text target)
  if(yieldtrack_text_script)
    target_link_options(${target} PRIVATE "LINKER:-T,${yieldtrack_text_script}")
    set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${yieldtrack_text_script}
                                                                ${CMAKE_CURRENT_SOURCE_DIR}/cli/hot_text.ld)
  endif()
endfunction()
yieldtrack_hot_text(yieldtrack_cli)

if(YIELDTRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test program per source folder: tests/<folder>/*.cpp -> test_<folder>.
  # Each links only its own folder's library (cli tests run the program).
  set(test_library_model yieldtrack_model)
  set(test_library_tracker yieldtrack_tracker)
  set(test_library_planner yieldtrack_planner)
  set(test_library_identify yieldtrack_identify)
  set(test_library_io yieldtrack_io)
  set(test_library_report yieldtrack_report)
  set(test_library_cli yieldtrack)
  set(test_library_study yieldtrack_study)
  set(test_library_concurrency yieldtrack_report)  # thread-safety tests, also under TSan
  set(test_filter_cli "-SweepMpi.*")  # registered below, with their own properties
  foreach(folder model tracker planner identify io report study cli concurrency)
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${folder}/*.cpp)
    if(test_sources)
      add_executable(test_${folder} ${test_sources})
      target_link_libraries(test_${folder} PRIVATE ${test_library_${folder}} GTest::gtest_main)
      target_include_directories(test_${folder} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      yieldtrack_precompile(test_${folder} <gtest/gtest.h> <nlohmann/json.hpp>)
      if(NOT folder STREQUAL "concurrency")
        add_dependencies(test_${folder} yieldtrack_cli)
      endif()
      target_compile_definitions(test_${folder} PRIVATE
        YIELDTRACK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
        YIELDTRACK_CLI="$<TARGET_FILE:yieldtrack_cli>"
        YIELDTRACK_HAVE_MPI=$<BOOL:${YIELDTRACK_HAVE_MPI}>
        YIELDTRACK_MPIEXEC="${MPIEXEC_EXECUTABLE}"
        YIELDTRACK_HOT_TEXT=$<BOOL:${YIELDTRACK_HOT_TEXT}>)
      if(NOT DEFINED test_filter_${folder})
        set(test_filter_${folder} "*")
      endif()
      gtest_discover_tests(test_${folder} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                           TEST_FILTER ${test_filter_${folder}}
                           DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${folder})
    endif()
  endforeach()
endif()

if(YIELDTRACK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(source ${bench_sources})
    get_filename_component(bench_name ${source} NAME_WE)
    add_executable(${bench_name} ${source})
    target_link_libraries(${bench_name} PRIVATE yieldtrack benchmark::benchmark)
    target_include_directories(${bench_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${bench_name} PRIVATE
      YIELDTRACK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      YIELDTRACK_CLI="$<TARGET_FILE:yieldtrack_cli>"
      YIELDTRACK_PROCESS_FLOOR="$<TARGET_FILE:yieldtrack_process_floor>"
      YIELDTRACK_HAVE_MPI=$<BOOL:${YIELDTRACK_HAVE_MPI}> YIELDTRACK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
    add_dependencies(${bench_name} yieldtrack_cli)
  endforeach()
  # The process floor of bench_process: a main that returns at once, linked
  # with the CLI's other objects so that it loads the same shared libraries and
  # relocates the same code as yieldtrack (scripts/bench compares the lists).
  set(floor_sources ${cli_sources})
  list(REMOVE_ITEM floor_sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
  add_executable(yieldtrack_process_floor bench/floor/process_floor.cpp ${floor_sources})
  target_link_libraries(yieldtrack_process_floor PRIVATE yieldtrack CLI11::CLI11)
  yieldtrack_hot_text(yieldtrack_process_floor)
  target_include_directories(yieldtrack_process_floor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(yieldtrack_process_floor PRIVATE
                             YIELDTRACK_VERSION="${PROJECT_VERSION}")
endif()

if(YIELDTRACK_PYTHON)
  add_subdirectory(python)
endif()

# --- install ---
# `cmake --install` puts the libraries, the public headers
# include/yieldtrack/<folder>/*.h, the umbrella header
# include/yieldtrack/yieldtrack.h, the yieldtrack program and an exported CMake
# package, so that a consumer writes
#   find_package(yieldtrack REQUIRED)
#   target_link_libraries(app PRIVATE yieldtrack::yieldtrack)
# The libraries are static by default; their private dependencies (muparser,
# NLopt, Boost headers) are found again by yieldtrackConfig.cmake because a
# static library's consumer links them. Ipopt, PLplot and MPI are linked only
# into the modules lib/yieldtrack/libyieldtrack_{ipopt,plplot,mpi}.so, opened at
# first use.
include(CMakePackageConfigHelpers)
target_include_directories(yieldtrack INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set(yieldtrack_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/yieldtrack)
install(TARGETS yieldtrack_model yieldtrack_tracker yieldtrack_planner yieldtrack_identify yieldtrack_io
                yieldtrack_report yieldtrack_study yieldtrack
        EXPORT yieldtrackTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS yieldtrack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS yieldtrack_ipopt yieldtrack_plplot yieldtrack_sqlite yieldtrack_ceres
        LIBRARY DESTINATION ${yieldtrack_module_dir})
if(YIELDTRACK_HAVE_MPI)
  install(TARGETS yieldtrack_mpi LIBRARY DESTINATION ${yieldtrack_module_dir})
endif()
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/yieldtrack
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT yieldtrackTargets NAMESPACE yieldtrack:: DESTINATION ${yieldtrack_package_dir})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/yieldtrackConfig.cmake.in [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(nlohmann_json 3.10)
find_dependency(muparser)
find_dependency(NLopt)
find_dependency(Boost 1.74)
find_dependency(PkgConfig)
include(${CMAKE_CURRENT_LIST_DIR}/yieldtrackTargets.cmake)
check_required_components(yieldtrack)
]=])
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/yieldtrackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/yieldtrackConfig.cmake INSTALL_DESTINATION ${yieldtrack_package_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/yieldtrackConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/yieldtrackConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/yieldtrackConfigVersion.cmake
        DESTINATION ${yieldtrack_package_dir})

# The sweep under mpirun (tests/cli/sweep_mpi_cli_test.cpp): a short timeout,
# so that a rank waiting forever fails the test instead of the CI run, and no
# LeakSanitizer for these tests only: Open MPI leaves memory allocated at exit,
# much of it in components it has unloaded (no module a suppression could name).
if(YIELDTRACK_BUILD_TESTS AND TARGET test_cli)
  gtest_discover_tests(test_cli TEST_FILTER "SweepMpi.*" WORKING_DIRECTORY
                       ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 60 LABELS cli ENVIRONMENT
                       "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
# Test-only: the study and CLI tests read and edit a journal with SQLite.
if(YIELDTRACK_BUILD_TESTS AND TARGET test_study)
  target_link_libraries(test_study PRIVATE SQLite::SQLite3)
  target_link_libraries(test_cli PRIVATE SQLite::SQLite3)
endif()
# Test-only: the report tests decode the PNG that rsvg-convert renders, with zlib.
find_package(ZLIB)
if(YIELDTRACK_BUILD_TESTS AND TARGET test_report AND ZLIB_FOUND)
  target_link_libraries(test_report PRIVATE ZLIB::ZLIB)
endif()
# Installs into a temporary prefix, builds examples/library against it, runs it.
if(YIELDTRACK_BUILD_TESTS)
  add_test(NAME install_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
                   -DSANITIZE=${YIELDTRACK_SANITIZE} -DHAVE_MPI=${YIELDTRACK_HAVE_MPI}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/examples/library/install_test.cmake)
  set_tests_properties(install_package PROPERTIES TIMEOUT 300)
endif()
# The manual: snippets run, C++ blocks and the umbrella header compile.
if(YIELDTRACK_BUILD_TESTS)
  include(tests/docs/docs_tests.cmake)
endif()
