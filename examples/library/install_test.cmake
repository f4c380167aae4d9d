# CTest script (test "install_package"): installs the build tree into a
# temporary prefix, configures and builds examples/library against that
# prefix only, runs the example and the installed program, checks the output;
# with MPI, runs the installed program under mpirun (the MPI plugin found in
# the installation) and again without the plugin (a clear error, exit code 1).
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DSANITIZE=ON]
#         [-DHAVE_MPI=ON -DMPIEXEC=...] -P install_test.cmake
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
set(plugin ${prefix}/lib/yieldtrack/libyieldtrack_mpi.so)
if(HAVE_MPI AND NOT EXISTS ${plugin})
  message(FATAL_ERROR "not installed: lib/yieldtrack/libyieldtrack_mpi.so")
endif()

set(flags "")
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
            -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
run("configure examples/library" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/library
    -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${flags})
run("build examples/library" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j 2)
run("run the example" ${WORK_DIR}/build/yieldtrack_library_example
    ${SOURCE_DIR}/examples/paper/model.json)
message(STATUS "example output:\n${run_output}")
if(NOT run_output MATCHES "certified rate L\\(y_ref\\) = [0-9]")
  message(FATAL_ERROR "the example did not print a certified rate")
endif()
run("installed yieldtrack --help" ${prefix}/bin/yieldtrack --help)
if(NOT run_output MATCHES "pipeline")
  message(FATAL_ERROR "the installed program does not list its commands")
endif()

if(HAVE_MPI)
  # Open MPI leaves memory allocated at exit (see the SweepMpi tests).
  set(mpirun ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 ${MPIEXEC} --allow-run-as-root
      --oversubscribe -np 1 ${prefix}/bin/yieldtrack sweep ${SOURCE_DIR}/examples/sweep/gains.json
      --quiet --no-figures)
  run("the installed program under mpirun" ${mpirun} --out-dir ${WORK_DIR}/sweep-mpi)
  if(NOT EXISTS ${WORK_DIR}/sweep-mpi/cases.csv)
    message(FATAL_ERROR "the sweep under mpirun wrote no cases.csv")
  endif()
  file(REMOVE ${plugin})
  execute_process(COMMAND ${mpirun} --out-dir ${WORK_DIR}/sweep-no-plugin RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "cannot open the MPI plugin libyieldtrack_mpi.so")
    message(FATAL_ERROR "without the plugin, mpirun ended with ${rc}:\n${out}\n${err}")
  endif()
endif()
