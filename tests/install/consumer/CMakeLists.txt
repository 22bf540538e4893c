# A student's project elsewhere, linking the installed toolkit.
cmake_minimum_required(VERSION 3.24)
project(consumer LANGUAGES CXX)
find_package(RLToolkit REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rl::tabular rl::text)
