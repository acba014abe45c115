# A project outside the fovx tree that uses an installed fovx the way a user would (docs/install.md).
# SHADOW_DIR, when given, is a folder of the consumer's own that holds core/, map/ … with the names of
# fovx's headers: it comes first on the include path, as a project's own folders do.
cmake_minimum_required(VERSION 3.22)
project(fovx_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fovx 0.1 REQUIRED)
add_executable(consumer main.cpp)
if(SHADOW_DIR)
  target_include_directories(consumer BEFORE PRIVATE ${SHADOW_DIR})
endif()
target_link_libraries(consumer PRIVATE fovx::fovx)
