# A standalone program that uses an installed yieldtrack:
#   cmake -S examples/library -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example && build-example/yieldtrack_library_example
cmake_minimum_required(VERSION 3.20)
project(yieldtrack_library_example LANGUAGES CXX)
# No C++ standard set here: yieldtrack::yieldtrack brings cxx_std_20.
find_package(yieldtrack 0.1 REQUIRED)

add_executable(yieldtrack_library_example main.cpp)
target_link_libraries(yieldtrack_library_example PRIVATE yieldtrack::yieldtrack)
