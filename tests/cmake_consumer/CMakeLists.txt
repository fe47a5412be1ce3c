# A project outside motionlab that uses its installed CMake package, the way
# a C++ user would: find_package(motionlab) and link motionlab::core (and
# motionlab::render when the package has it). Built and run by
# tools/check_cmake_package.sh against `cmake --install build --prefix P`.
cmake_minimum_required(VERSION 3.18)
project(motionlab_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(motionlab 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE motionlab::core)
if(motionlab_render_FOUND)
  target_link_libraries(consumer PRIVATE motionlab::render)
  target_compile_definitions(consumer PRIVATE CONSUMER_WITH_RENDER=1)
endif()
