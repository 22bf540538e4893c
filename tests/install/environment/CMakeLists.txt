# A student's problem, registered in the catalogue from the file that defines it.
cmake_minimum_required(VERSION 3.24)
project(student_environment LANGUAGES CXX)
find_package(RLToolkit REQUIRED)
add_executable(student-environment main.cpp corridor.cpp)
target_link_libraries(student-environment PRIVATE rl::tabular)
