# A project outside the fovx tree that uses an installed fovx the way a user would (docs/install.md).
cmake_minimum_required(VERSION 3.22)
project(fovx_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fovx 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fovx::fovx)
