# The examples: each examples/NN_name.cpp is built against the core as
# build/examples/NN_name, and, with the tests on, registered with ctest as
# example.NN_name.cpp, beside its twins example.NN_name.py (the in-place
# Python package of bindings/python) and example.NN_name.m (octave-cli with the
# wrappers and the MEX gateway on the path, as the octave.* tests have them).
# tests/python/test_examples.py checks that the three print the same lines.
file(GLOB MOTIONLAB_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${MOTIONLAB_EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
  target_link_libraries(example_${name} PRIVATE motionlab_core)
  target_compile_options(example_${name} PRIVATE -Wall -Wextra)
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name}
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  if(NOT MOTIONLAB_TESTS)
    continue()
  endif()
  add_test(NAME example.${name}.cpp COMMAND example_${name})
  set_tests_properties(example.${name}.cpp PROPERTIES TIMEOUT 60 LABELS example)
  set(py ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py)
  # The Python form needs the extension next to the package sources (INPLACE).
  if(MOTIONLAB_PYTHON AND MOTIONLAB_INPLACE AND EXISTS ${py})
    add_test(NAME example.${name}.py COMMAND ${Python_EXECUTABLE} ${py})
    set_tests_properties(example.${name}.py PROPERTIES TIMEOUT 60 LABELS example
      ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python")
  endif()
  set(m ${CMAKE_CURRENT_SOURCE_DIR}/${name}.m)
  if(MOTIONLAB_HAVE_OCTAVE AND EXISTS ${m})
    add_test(NAME example.${name}.m
      COMMAND ${OCTAVE_CLI} --no-gui --no-window-system --quiet --norc --no-history
              --eval "addpath('${PROJECT_SOURCE_DIR}/bindings/octave/inst'); addpath('${CMAKE_BINARY_DIR}/octave'); run('${m}');")
    set_tests_properties(example.${name}.m PROPERTIES TIMEOUT 60 LABELS example)
  endif()
endforeach()
