# Your own project on the installed toolkit: copy this folder anywhere, then
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where the toolkit is installed>
#   cmake --build build && ctest --test-dir build && build/my-agent
cmake_minimum_required(VERSION 3.24)
project(my_rl_project LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(RLToolkit REQUIRED)
find_package(GTest REQUIRED)
enable_testing()

# The agent beside the toolkit's UCB1 and ε-greedy on the 10-armed testbed.
add_executable(my-agent main.cpp)
target_link_libraries(my-agent PRIVATE rl::bandits)

# Its test.
add_executable(my-agent-test my_agent_test.cpp)
target_link_libraries(my-agent-test PRIVATE rl::bandits GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(my-agent-test)
