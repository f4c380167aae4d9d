# The manual's tests (tests/docs/snippets.py): every fence of README.md,
# CONTRIBUTING.md, CHANGELOG.md, docs/*.md and examples/*/README.md is tagged; every ```sh block runs with the
# built yieldtrack first on PATH; every ```cpp block and the umbrella header's
# example compile (docs_snippets, built by the test docs_compile) and the
# blocks with a main() run; quoted output matches; the umbrella header and
# every public header compile alone (docs_umbrella_alone, docs_headers_alone).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(docs_script ${PROJECT_SOURCE_DIR}/tests/docs/snippets.py)
file(GLOB docs_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md
     ${PROJECT_SOURCE_DIR}/examples/*/README.md)
list(PREPEND docs_pages ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CONTRIBUTING.md
     ${PROJECT_SOURCE_DIR}/CHANGELOG.md)
set(docs_umbrella ${PROJECT_SOURCE_DIR}/include/yieldtrack/yieldtrack.h)
set(docs_generated ${CMAKE_CURRENT_BINARY_DIR}/docs_snippets.cpp)
add_custom_command(OUTPUT ${docs_generated}
  COMMAND Python3::Interpreter ${docs_script} extract-cpp --root ${PROJECT_SOURCE_DIR}
          --output ${docs_generated} --umbrella ${docs_umbrella} ${docs_pages}
  DEPENDS ${docs_script} ${docs_pages} ${docs_umbrella}
  COMMENT "Extracting the manual's C++ snippets")
add_executable(docs_snippets EXCLUDE_FROM_ALL ${docs_generated})
target_link_libraries(docs_snippets PRIVATE yieldtrack)
add_executable(docs_umbrella_alone EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/tests/docs/umbrella_alone.cpp)
target_link_libraries(docs_umbrella_alone PRIVATE yieldtrack)
# Every public header compiles on its own (one translation unit each).
file(GLOB_RECURSE docs_public_headers CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/yieldtrack/*.h)
set(docs_header_units "")
foreach(header ${docs_public_headers})
  file(RELATIVE_PATH header_name ${PROJECT_SOURCE_DIR}/include ${header})
  string(REGEX REPLACE "[/.]" "_" unit_name "${header_name}")
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_alone/${unit_name}.cpp)
  set(unit_text "#include <${header_name}>  // alone: the header includes what it needs\n")
  if(EXISTS ${unit})
    file(READ ${unit} old_text)
  endif()
  if(NOT EXISTS ${unit} OR NOT old_text STREQUAL unit_text)
    file(WRITE ${unit} "${unit_text}")
  endif()
  list(APPEND docs_header_units ${unit})
endforeach()
add_library(docs_headers_alone OBJECT EXCLUDE_FROM_ALL ${docs_header_units})
set_target_properties(docs_headers_alone PROPERTIES UNITY_BUILD OFF)  # each header really alone
target_link_libraries(docs_headers_alone PRIVATE yieldtrack)

add_test(NAME docs_fences COMMAND Python3::Interpreter ${docs_script} fences ${docs_pages})
add_test(NAME docs_links COMMAND Python3::Interpreter ${docs_script} links ${docs_pages})
add_test(NAME docs_equation_functions_exist
         COMMAND Python3::Interpreter ${docs_script} names ${PROJECT_SOURCE_DIR}/docs/equations.md
                 --root ${PROJECT_SOURCE_DIR})
add_test(NAME docs_readme_lists_every_command
         COMMAND Python3::Interpreter ${docs_script} commands --root ${PROJECT_SOURCE_DIR}
                 --cli $<TARGET_FILE:yieldtrack_cli>)
add_test(NAME docs_no_internal_references
         COMMAND Python3::Interpreter ${docs_script} internal --root ${PROJECT_SOURCE_DIR})
add_test(NAME docs_ci_runs_readme_test_command
         COMMAND Python3::Interpreter ${docs_script} ci --root ${PROJECT_SOURCE_DIR})
add_test(NAME docs_compile
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}
                 --target docs_snippets docs_umbrella_alone docs_headers_alone)
# COST: the longest tests start first, so that ctest -j packs them with the short ones.
set_tests_properties(docs_compile PROPERTIES FIXTURES_SETUP docs_programs TIMEOUT 900 COST 1000
                     RESOURCE_LOCK build_tree)
foreach(page ${docs_pages})
  file(RELATIVE_PATH page_name ${PROJECT_SOURCE_DIR} ${page})
  string(REGEX REPLACE "[/.]" "_" test_name "docs_run_${page_name}")
  string(REGEX REPLACE "_md$" "" test_name "${test_name}")
  add_test(NAME ${test_name}
           COMMAND Python3::Interpreter ${docs_script} run ${page} --root ${PROJECT_SOURCE_DIR}
                   --cli $<TARGET_FILE:yieldtrack_cli> --snippets $<TARGET_FILE:docs_snippets>)
  set_tests_properties(${test_name} PROPERTIES FIXTURES_REQUIRED docs_programs TIMEOUT 600)
endforeach()

# The JSON Schemas of docs/schema/ against the examples and the readers.
add_test(NAME docs_schemas
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/schemas.py
                 --root ${PROJECT_SOURCE_DIR} --cli $<TARGET_FILE:yieldtrack_cli>)
set_tests_properties(docs_schemas PROPERTIES TIMEOUT 900 COST 500)
