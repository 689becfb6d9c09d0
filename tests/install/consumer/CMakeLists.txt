# A program of someone else's, built against an installed isc: what
# tests/install/install_test.sh configures and builds after `cmake --install`.
cmake_minimum_required(VERSION 3.20)
project(isc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(isc CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE isc::isc)
