# A student's bandit agent, run next to the built-in ones by the installed toolkit.
cmake_minimum_required(VERSION 3.24)
project(student_agent LANGUAGES CXX)
find_package(RLToolkit REQUIRED)
add_executable(student-agent main.cpp)
target_link_libraries(student-agent PRIVATE rl::bandits)
