# The Python module `yieldtrack`: a compiled extension `_yieldtrack` (pybind11)
# and a thin package (__init__.py, type stubs) assembled in build/python/yieldtrack,
# so that PYTHONPATH=build/python makes `import yieldtrack` work (scripts/python).
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_yieldtrack NO_EXTRAS ${python_sources})
target_link_libraries(_yieldtrack PRIVATE yieldtrack)
target_include_directories(_yieldtrack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(_yieldtrack PRIVATE YIELDTRACK_VERSION="${PROJECT_VERSION}")
set(python_package_dir ${PROJECT_BINARY_DIR}/python/yieldtrack)
set_target_properties(_yieldtrack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${python_package_dir})

file(GLOB python_package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/yieldtrack/*)
add_custom_target(yieldtrack_python_package ALL
                  COMMAND ${CMAKE_COMMAND} -E make_directory ${python_package_dir}
                  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${python_package_files}
                          ${python_package_dir}
                  COMMENT "Python package files -> ${python_package_dir}")
add_dependencies(_yieldtrack yieldtrack_python_package)

# scripts/python runs this interpreter with the package on its path.
file(WRITE ${PROJECT_BINARY_DIR}/python/interpreter "${Python3_EXECUTABLE}\n")

if(YIELDTRACK_BUILD_TESTS)
  # The module is loaded by the interpreter, which is not instrumented: under
  # the sanitizers the runtimes are preloaded (leaks of the interpreter itself
  # are not ours, so leak detection is off for this test).
  set(python_test_environment
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
      "YIELDTRACK_CLI=$<TARGET_FILE:yieldtrack_cli>"
      "YIELDTRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "MPLBACKEND=Agg")
  if(YIELDTRACK_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                    OUTPUT_VARIABLE ubsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_test_environment "LD_PRELOAD=${asan_runtime}:${ubsan_runtime}"
         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  # COST: the longest tests start first, so that ctest -j packs them with the short ones
  set_tests_properties(python_module PROPERTIES TIMEOUT 600 COST 300
                       ENVIRONMENT "${python_test_environment}")
endif()
