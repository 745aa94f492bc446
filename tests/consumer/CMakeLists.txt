# A separate project that uses an installed midair through find_package (test of the
# install/export rules; driven by tests/consumer/run.sh from CTest).
cmake_minimum_required(VERSION 3.20)
project(midair_consumer LANGUAGES CXX)
find_package(midair 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE midair::midair)
