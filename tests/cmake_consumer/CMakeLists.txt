# A project outside motionlab that uses its installed CMake package, the way
# a C++ user would: find_package(motionlab) and link motionlab::core (and
# motionlab::render when the package has it). Built and run by
# tools/check_cmake_package.sh against `cmake --install build --prefix P`.
cmake_minimum_required(VERSION 3.18)
project(motionlab_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# MOTIONLAB_SOURCE_DIR set: the other way in, add_subdirectory() of the
# source tree, which must then bring only the libraries (no bindings, tests
# or benchmarks: those default to ON for the top-level project only).
if(MOTIONLAB_SOURCE_DIR)
  add_subdirectory(${MOTIONLAB_SOURCE_DIR} motionlab)
  get_property(made DIRECTORY ${MOTIONLAB_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
  list(REMOVE_ITEM made motionlab_core motionlab_render)
  if(made)
    message(FATAL_ERROR "add_subdirectory(motionlab) made more than the libraries: ${made}")
  endif()
  set(motionlab_render_FOUND ${MOTIONLAB_RENDERER})
else()
  find_package(motionlab 0.1 REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE motionlab::core)
if(motionlab_render_FOUND)
  target_link_libraries(consumer PRIVATE motionlab::render)
  target_compile_definitions(consumer PRIVATE CONSUMER_WITH_RENDER=1)
endif()
