# A student's TD control learner, registered by name: the installed lesson-control body, linked
# here, offers it as --method and in --compare.
cmake_minimum_required(VERSION 3.24)
project(student_learner LANGUAGES CXX)
find_package(RLToolkit REQUIRED)
add_executable(my-lesson-control main.cpp tree_backup.cpp)
target_link_libraries(my-lesson-control PRIVATE rl::lesson_control)
