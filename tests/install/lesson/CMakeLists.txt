# A student's own lesson, with the toolkit's shared flags (--seed, --quick, --color, --ascii, ...).
cmake_minimum_required(VERSION 3.24)
project(student_lesson LANGUAGES CXX)
find_package(RLToolkit REQUIRED)
add_executable(lesson-geometric main.cpp)
target_link_libraries(lesson-geometric PRIVATE rl::cli rl::text)
