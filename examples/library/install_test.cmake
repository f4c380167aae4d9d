# CTest script (test "install_package"): installs the build tree into a
# temporary prefix, configures and builds examples/library against that
# prefix only, runs the example and the installed program, checks the output.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DSANITIZE=ON] [-DHAVE_MPI=ON]
#         -P install_test.cmake
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file include/yieldtrack/yieldtrack.h include/yieldtrack/model/equilibrium.h
             include/yieldtrack/report/plot.h lib/cmake/yieldtrack/yieldtrackConfig.cmake
             lib/cmake/yieldtrack/yieldtrackConfigVersion.cmake bin/yieldtrack)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
# The modules opened at first use; the MPI one in a build with MPI.
set(modules ipopt plplot)
if(HAVE_MPI)
  list(APPEND modules mpi)
endif()
foreach(module ${modules})
  if(NOT EXISTS ${prefix}/lib/yieldtrack/libyieldtrack_${module}.so)
    message(FATAL_ERROR "not installed: lib/yieldtrack/libyieldtrack_${module}.so")
  endif()
endforeach()

set(flags "")
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
            -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
run("configure examples/library" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/library
    -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${flags})
run("build examples/library" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j 2)
# The modules (Ipopt, PLplot) are taken from the installation, not the build tree.
run("run the example" ${CMAKE_COMMAND} -E env YIELDTRACK_MODULE_DIR=${prefix}/lib/yieldtrack
    ${WORK_DIR}/build/yieldtrack_library_example
    ${SOURCE_DIR}/examples/paper/model.json)
message(STATUS "example output:\n${run_output}")
if(NOT run_output MATCHES "certified rate L\\(y_ref\\) = [0-9]")
  message(FATAL_ERROR "the example did not print a certified rate")
endif()
run("installed yieldtrack --help" ${prefix}/bin/yieldtrack --help)
if(NOT run_output MATCHES "pipeline")
  message(FATAL_ERROR "the installed program does not list its commands")
endif()
