cmake_minimum_required(VERSION 3.20)
project(yieldtrack VERSION 0.1.0 LANGUAGES CXX)

# yieldtrack: planning and certifying yield references for age-structured
# chemostats. One library per source folder; data flows one way:
#   expr -> model -> {tracker, planner} -> identify -> io -> report -> workflow -> study -> cli
# The libraries export cxx_std_20 (their public headers use <span>); the
# standard is also the default of every target built here.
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

add_compile_options(-Wall -Wextra)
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
                      $<$<CONFIG:Release>:-Wno-stringop-overflow> $<$<CONFIG:Release>:-Wno-restrict>
                      $<$<CONFIG:Release>:-Wno-stringop-overread>)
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
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)

include(GNUInstallDirs)

# Precompiled headers: each group of targets compiled with the same flags
# shares one (REUSE_FROM), built by a target of its own that compiles an
# empty file with the group's headers and no flags of any one member (a macro
# defined when a header is precompiled must be defined where it is used).
# Libraries are position-independent code (the Python module links them),
# test programs are not, and a header a target does not use stays out of its
# precompiled header:
#   yieldtrack_pch_numerics: the standard headers and Eigen (model, tracker, planner)
#   yieldtrack_pch_json:     the same and nlohmann/json (io, report, study, the commands)
#   yieldtrack_pch_tests:    the same and GoogleTest (every test_<folder>)
# -Winvalid-pch: a precompiled header that the compiler refuses is an error
# under YIELDTRACK_WERROR instead of a silently slower build.
function(yieldtrack_precompiled_headers name pic)
  cmake_parse_arguments(PARSE_ARGV 2 pch "" "" "LINK;HEADERS")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp "// precompiles the headers of ${name}\n")
  add_library(${name} OBJECT ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${pch_LINK})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ${pic} UNITY_BUILD OFF)
  if(YIELDTRACK_PCH)
    target_precompile_headers(${name} PRIVATE <string> <vector> <memory> <functional>
                              <Eigen/Dense> ${pch_HEADERS})
    target_compile_options(${name} PRIVATE -Winvalid-pch)
  endif()
endfunction()
function(yieldtrack_reuse_precompiled target from)
  if(YIELDTRACK_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
    target_compile_options(${target} PRIVATE -Winvalid-pch)
  endif()
endfunction()
yieldtrack_precompiled_headers(yieldtrack_pch_numerics ON LINK Eigen3::Eigen)
yieldtrack_precompiled_headers(yieldtrack_pch_json ON LINK Eigen3::Eigen nlohmann_json::nlohmann_json
                               HEADERS <nlohmann/json.hpp>)

# A library made of every .cpp in a source folder (not in its subfolders).
# Its public headers live in include/yieldtrack/<folder>/ and are included
# everywhere as <yieldtrack/<folder>/name.h>; headers private to a folder stay
# beside its sources and are included as "folder/name.h" from the project root.
function(yieldtrack_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(${name} ${sources})
  add_library(yieldtrack::${name} ALIAS ${name})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${name} PUBLIC cxx_std_20)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# Header-only dependencies of the libraries' sources, not of their headers:
# nothing for a consumer of the installed package to find.
set(yieldtrack_boost $<BUILD_INTERFACE:Boost::headers>)

# The formula language (expression trees, interval arithmetic), below model.
yieldtrack_library(yieldtrack_expr expr)
target_link_libraries(yieldtrack_expr PRIVATE PkgConfig::MPFR)

yieldtrack_library(yieldtrack_model model)
target_link_libraries(yieldtrack_model PUBLIC yieldtrack_expr Eigen3::Eigen
                      PRIVATE ${yieldtrack_boost})
yieldtrack_reuse_precompiled(yieldtrack_model yieldtrack_pch_numerics)

yieldtrack_library(yieldtrack_tracker tracker)
target_link_libraries(yieldtrack_tracker PUBLIC yieldtrack_model
                      PRIVATE NLopt::nlopt ${yieldtrack_boost})
yieldtrack_reuse_precompiled(yieldtrack_tracker yieldtrack_pch_numerics)

# Ipopt: Debian's shared library and its linear solver (pkg-config ipopt).
yieldtrack_library(yieldtrack_planner planner)
target_link_libraries(yieldtrack_planner PUBLIC yieldtrack_model PRIVATE PkgConfig::IPOPT)
yieldtrack_reuse_precompiled(yieldtrack_planner yieldtrack_pch_numerics)

# Identification (yieldtrack fit, design-experiment): the model's constants
# from reactor logs by bounded least squares (Ceres Solver: libceres-dev), on
# the exact plant's free output. Above model/ and tracker/, below io/.
find_package(Ceres REQUIRED)
yieldtrack_library(yieldtrack_identify identify)
target_link_libraries(yieldtrack_identify PUBLIC yieldtrack_tracker
                      PRIVATE Ceres::ceres ${yieldtrack_boost})
yieldtrack_reuse_precompiled(yieldtrack_identify yieldtrack_pch_numerics)

yieldtrack_library(yieldtrack_io io)
target_link_libraries(yieldtrack_io PUBLIC yieldtrack_model yieldtrack_tracker yieldtrack_planner
                      yieldtrack_identify nlohmann_json::nlohmann_json)
yieldtrack_reuse_precompiled(yieldtrack_io yieldtrack_pch_json)

yieldtrack_library(yieldtrack_report report)
target_link_libraries(yieldtrack_report PUBLIC yieldtrack_io PRIVATE PkgConfig::PLPLOT)
yieldtrack_reuse_precompiled(yieldtrack_report yieldtrack_pch_json)

# Workflows (the pipeline: plan, verify, certify, report), above report/, below study/.
yieldtrack_library(yieldtrack_workflow workflow)
target_link_libraries(yieldtrack_workflow PUBLIC yieldtrack_report)
yieldtrack_reuse_precompiled(yieldtrack_workflow yieldtrack_pch_json)

# Design studies (yieldtrack sweep): the SQLite journal, and MPI (study/mpi/)
# whenever an MPI is found (Open MPI: libopenmpi-dev), otherwise a
# one-process stand-in that refuses to run under mpirun. -DYIELDTRACK_MPI=OFF
# builds without MPI. MPI is the one dependency that must stay optional at run
# time (a process not started by an MPI launcher must not load Open MPI): it
# is linked only into the plugin libyieldtrack_mpi.so, which the study
# library opens in a process an MPI launcher started (study/mpi/mpi_plugin.h).
option(YIELDTRACK_MPI "Build the sweep with MPI when MPI is found (OFF: never)" ON)
if(YIELDTRACK_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (no MPI-2 C++ bindings)
  find_package(MPI COMPONENTS CXX)
endif()
yieldtrack_library(yieldtrack_study study)
target_link_libraries(yieldtrack_study PUBLIC yieldtrack_workflow
                      PRIVATE SQLite::SQLite3 ${yieldtrack_boost})
target_sources(yieldtrack_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/launcher.cpp)
set(yieldtrack_plugin_dir ${CMAKE_INSTALL_LIBDIR}/yieldtrack)
if(MPI_CXX_FOUND)
  set(mpi_plugin_loader ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/mpi_plugin_loader.cpp)
  target_sources(yieldtrack_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/mpi_session.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/mpi_distribution.cpp ${mpi_plugin_loader})
  target_link_libraries(yieldtrack_study PRIVATE ${CMAKE_DL_LIBS})
  # Where the loader looks after its environment variable and its own
  # directory: lib/yieldtrack relative to bin/, and in the installation prefix.
  file(RELATIVE_PATH plugin_relative_dir ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_PREFIX}/${yieldtrack_plugin_dir})
  set_source_files_properties(${mpi_plugin_loader} PROPERTIES COMPILE_DEFINITIONS
    "YIELDTRACK_MPI_PLUGIN_RELATIVE_DIR=\"${plugin_relative_dir}\";YIELDTRACK_MPI_PLUGIN_INSTALL_DIR=\"${CMAKE_INSTALL_PREFIX}/${yieldtrack_plugin_dir}\"")
  add_library(yieldtrack_mpi MODULE ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/mpi_plugin.cpp)
  target_include_directories(yieldtrack_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(yieldtrack_mpi PRIVATE MPI::MPI_CXX)
  target_link_options(yieldtrack_mpi PRIVATE -Wl,--no-undefined)
  add_dependencies(yieldtrack_study yieldtrack_mpi)
  set(YIELDTRACK_HAVE_MPI ON)
else()
  target_sources(yieldtrack_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi/no_mpi.cpp)
  set(YIELDTRACK_HAVE_MPI OFF)
endif()
message(STATUS "yieldtrack: sweep with MPI: ${YIELDTRACK_HAVE_MPI}")
yieldtrack_reuse_precompiled(yieldtrack_study yieldtrack_pch_json)

# The umbrella target users link: yieldtrack::yieldtrack.
add_library(yieldtrack INTERFACE)
add_library(yieldtrack::yieldtrack ALIAS yieldtrack)
target_link_libraries(yieldtrack INTERFACE yieldtrack_model yieldtrack_tracker yieldtrack_planner
                      yieldtrack_identify yieldtrack_io yieldtrack_report yieldtrack_workflow yieldtrack_study)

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

# The program: the commands (cli/*.cpp but main.cpp) compiled once, linked
# into yieldtrack and into the process floor of bench_process.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(yieldtrack_commands OBJECT ${cli_sources})
target_link_libraries(yieldtrack_commands PUBLIC yieldtrack CLI11::CLI11)
target_include_directories(yieldtrack_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(yieldtrack_commands PUBLIC YIELDTRACK_VERSION="${PROJECT_VERSION}")
set_target_properties(yieldtrack_commands PROPERTIES POSITION_INDEPENDENT_CODE ON)
yieldtrack_reuse_precompiled(yieldtrack_commands yieldtrack_pch_json)
add_executable(yieldtrack_cli ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
set_target_properties(yieldtrack_cli PROPERTIES OUTPUT_NAME yieldtrack)
target_link_libraries(yieldtrack_cli PRIVATE yieldtrack_commands)

if(YIELDTRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  yieldtrack_precompiled_headers(yieldtrack_pch_tests OFF LINK Eigen3::Eigen
    nlohmann_json::nlohmann_json GTest::gtest HEADERS <nlohmann/json.hpp> <gtest/gtest.h>)
  # One test program per source folder: tests/<folder>/*.cpp -> test_<folder>.
  # Each links only its own folder's library; tests/cli runs the program
  # (YIELDTRACK_CLI), so test_cli alone depends on it.
  set(test_library_expr yieldtrack_expr)
  set(test_library_model yieldtrack_model)
  set(test_library_tracker yieldtrack_tracker)
  set(test_library_planner yieldtrack_planner)
  set(test_library_identify yieldtrack_identify)
  set(test_library_io yieldtrack_io)
  set(test_library_report yieldtrack_report)
  set(test_library_workflow yieldtrack_workflow)
  set(test_library_cli yieldtrack)
  set(test_library_study yieldtrack_study)
  set(test_library_concurrency yieldtrack_report)  # thread-safety tests, also under TSan
  set(test_filter_cli "-SweepMpi.*")  # registered below, with their own properties
  foreach(folder expr model tracker planner identify io report workflow study cli concurrency)
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${folder}/*.cpp)
    if(test_sources)
      add_executable(test_${folder} ${test_sources})
      target_link_libraries(test_${folder} PRIVATE ${test_library_${folder}} GTest::gtest_main)
      target_include_directories(test_${folder} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      if(NOT folder STREQUAL "expr")  # no Eigen or JSON below model
        yieldtrack_reuse_precompiled(test_${folder} yieldtrack_pch_tests)
      endif()
      target_compile_definitions(test_${folder} PRIVATE
                                 YIELDTRACK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
      if(NOT DEFINED test_filter_${folder})
        set(test_filter_${folder} "*")
      endif()
      gtest_discover_tests(test_${folder} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                           TEST_FILTER ${test_filter_${folder}}
                           DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${folder})
    endif()
  endforeach()
  add_dependencies(test_cli yieldtrack_cli)
  target_compile_definitions(test_cli PRIVATE YIELDTRACK_CLI="$<TARGET_FILE:yieldtrack_cli>"
    YIELDTRACK_HAVE_MPI=$<BOOL:${YIELDTRACK_HAVE_MPI}> YIELDTRACK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  # The study and CLI tests read and edit a journal with SQLite.
  target_link_libraries(test_study PRIVATE SQLite::SQLite3)
  target_link_libraries(test_cli PRIVATE SQLite::SQLite3)
  # The formula tests compute reference values with MPFR.
  target_link_libraries(test_expr PRIVATE PkgConfig::MPFR)
  # GCC 12 at -O1 with the sanitizers reports a variable of libstdc++'s <regex>
  # automaton as maybe uninitialized (the formula corpus's regular expressions);
  # the report is inside libstdc++, not in this code.
  if(YIELDTRACK_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(test_expr PRIVATE -Wno-maybe-uninitialized)
  endif()
  # The report tests decode the PNG that rsvg-convert renders, with zlib.
  find_package(ZLIB)
  if(ZLIB_FOUND)
    target_link_libraries(test_report PRIVATE ZLIB::ZLIB)
  endif()
  # The sweep under mpirun (tests/cli/sweep_mpi_cli_test.cpp): a short
  # timeout, so that a rank waiting forever fails the test instead of the CI
  # run, and no LeakSanitizer for these tests only: Open MPI leaves memory
  # allocated at exit, much of it in components it has unloaded (no module a
  # suppression could name).
  gtest_discover_tests(test_cli TEST_FILTER "SweepMpi.*" WORKING_DIRECTORY
                       ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 60 LABELS cli ENVIRONMENT
                       "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

if(YIELDTRACK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  # The process floor of bench_process: a main that returns at once, linked
  # with the commands' objects so that it loads the same shared libraries and
  # relocates the same code as yieldtrack (scripts/bench compares the lists).
  add_executable(yieldtrack_process_floor bench/floor/process_floor.cpp)
  target_link_libraries(yieldtrack_process_floor PRIVATE yieldtrack_commands)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(source ${bench_sources})
    get_filename_component(bench_name ${source} NAME_WE)
    add_executable(${bench_name} ${source})
    target_link_libraries(${bench_name} PRIVATE yieldtrack benchmark::benchmark)
    target_include_directories(${bench_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${bench_name} PRIVATE
      YIELDTRACK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
  # The benchmarks that run the program (and, for bench_process, the floor).
  foreach(bench_name bench_fit bench_model bench_process bench_sweep)
    add_dependencies(${bench_name} yieldtrack_cli)
    target_compile_definitions(${bench_name} PRIVATE
      YIELDTRACK_CLI="$<TARGET_FILE:yieldtrack_cli>"
      YIELDTRACK_PROCESS_FLOOR="$<TARGET_FILE:yieldtrack_process_floor>"
      YIELDTRACK_HAVE_MPI=$<BOOL:${YIELDTRACK_HAVE_MPI}> YIELDTRACK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endforeach()
  add_dependencies(bench_process yieldtrack_process_floor)
endif()

if(YIELDTRACK_PYTHON)
  add_subdirectory(python)
endif()

# --- install ---
# `cmake --install` puts the libraries, the public headers
# include/yieldtrack/<folder>/*.h, the umbrella header
# include/yieldtrack/yieldtrack.h, the yieldtrack program, the MPI plugin
# (lib/yieldtrack/libyieldtrack_mpi.so) and an exported CMake package, so that
# a consumer writes
#   find_package(yieldtrack REQUIRED)
#   target_link_libraries(app PRIVATE yieldtrack::yieldtrack)
# The libraries are static by default; the libraries they link (MPFR, Ceres,
# NLopt, Ipopt, PLplot, SQLite) are found again by yieldtrackConfig.cmake
# because a static library's consumer links them, as are Eigen and
# nlohmann_json, which the public headers include.
include(CMakePackageConfigHelpers)
target_include_directories(yieldtrack INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set(yieldtrack_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/yieldtrack)
install(TARGETS yieldtrack_expr yieldtrack_model yieldtrack_tracker yieldtrack_planner
                yieldtrack_identify yieldtrack_io yieldtrack_report yieldtrack_workflow
                yieldtrack_study yieldtrack
        EXPORT yieldtrackTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS yieldtrack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(YIELDTRACK_HAVE_MPI)
  install(TARGETS yieldtrack_mpi LIBRARY DESTINATION ${yieldtrack_plugin_dir})
endif()
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/yieldtrack
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT yieldtrackTargets NAMESPACE yieldtrack:: DESTINATION ${yieldtrack_package_dir})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/yieldtrackConfig.cmake.in [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(nlohmann_json 3.10)
find_dependency(NLopt)
find_dependency(Ceres)
find_dependency(SQLite3)
find_dependency(PkgConfig)
pkg_check_modules(IPOPT REQUIRED QUIET IMPORTED_TARGET ipopt)
pkg_check_modules(PLPLOT REQUIRED QUIET IMPORTED_TARGET plplot-c++)
pkg_check_modules(MPFR REQUIRED QUIET IMPORTED_TARGET mpfr)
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

if(YIELDTRACK_BUILD_TESTS)
  # Installs into a temporary prefix, builds examples/library against it, runs
  # it, and runs the installed program under mpirun (the MPI plugin found in
  # the installation, and a clear error once it is removed).
  add_test(NAME install_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
                   -DSANITIZE=${YIELDTRACK_SANITIZE} -DHAVE_MPI=${YIELDTRACK_HAVE_MPI}
                   -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/examples/library/install_test.cmake)
  set_tests_properties(install_package PROPERTIES TIMEOUT 300)
  # The manual: snippets run, C++ blocks and the umbrella header compile.
  include(tests/docs/docs_tests.cmake)
endif()
