cmake_minimum_required(VERSION 3.18)
project(motionlab VERSION 0.1.0 LANGUAGES CXX)

# One build for everything: the core, the Python module, the Octave MEX
# gateway, the offscreen renderer and the C++ tests. Each part can be
# switched off; every source file is picked up by its folder, so adding a
# module never means editing this file.
#
# Added to another project with add_subdirectory(), only the C++ libraries
# (motionlab::core, motionlab::render) are built by default: the bindings,
# tests and benchmarks default to ON for the top-level project only, so an
# embedding build neither needs pybind11, Octave or GoogleTest nor compiles
# what it does not use. (PROJECT_IS_TOP_LEVEL needs CMake 3.21.)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(MOTIONLAB_TOP_LEVEL ON)
else()
  set(MOTIONLAB_TOP_LEVEL OFF)
endif()
option(MOTIONLAB_PYTHON   "Build the pybind11 module motionlab._core" ${MOTIONLAB_TOP_LEVEL})
option(MOTIONLAB_OCTAVE   "Build the Octave MEX gateway (when Octave is found)" ${MOTIONLAB_TOP_LEVEL})
option(MOTIONLAB_RENDERER "Build the offscreen OpenGL renderer" ON)
option(MOTIONLAB_TESTS    "Build the C++ tests and register Octave tests with ctest" ${MOTIONLAB_TOP_LEVEL})
option(MOTIONLAB_INPLACE  "Copy the built Python extension next to the package sources" ${MOTIONLAB_TOP_LEVEL})
# The wheel (scikit-build-core sets SKBUILD) holds the Python package only.
if(SKBUILD)
  set(MOTIONLAB_INSTALL_DEFAULT OFF)
else()
  set(MOTIONLAB_INSTALL_DEFAULT ${MOTIONLAB_TOP_LEVEL})
endif()
option(MOTIONLAB_INSTALL  "Install the headers, libraries and CMake package (find_package(motionlab))"
       ${MOTIONLAB_INSTALL_DEFAULT})

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)

# ---- core -----------------------------------------------------------------
file(GLOB MOTIONLAB_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/src/*.cpp)
add_library(motionlab_core STATIC ${MOTIONLAB_CORE_SOURCES})
add_library(motionlab::core ALIAS motionlab_core)
set_target_properties(motionlab_core PROPERTIES EXPORT_NAME core)
target_include_directories(motionlab_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(motionlab_core PUBLIC Eigen3::Eigen NLopt::nlopt)
target_compile_options(motionlab_core PRIVATE -Wall -Wextra)

# ---- renderer -------------------------------------------------------------
# The GL backends (OSMesa, EGL) are opened with dlopen at run time, so the
# library links to neither and the rest of motionlab works without them.
file(GLOB MOTIONLAB_RENDER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/render/*.cpp)
if(MOTIONLAB_RENDERER AND NOT MOTIONLAB_RENDER_SOURCES)
  set(MOTIONLAB_RENDERER OFF)
endif()
if(MOTIONLAB_RENDERER)
  find_package(PNG REQUIRED)
  find_package(Freetype)
  add_library(motionlab_render STATIC ${MOTIONLAB_RENDER_SOURCES})
  add_library(motionlab::render ALIAS motionlab_render)
  set_target_properties(motionlab_render PROPERTIES EXPORT_NAME render)
  target_include_directories(motionlab_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                              PRIVATE ${PROJECT_SOURCE_DIR}/core/render)
  target_link_libraries(motionlab_render PUBLIC motionlab_core PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
  if(Freetype_FOUND)
    target_link_libraries(motionlab_render PRIVATE Freetype::Freetype)
    target_compile_definitions(motionlab_render PRIVATE MOTIONLAB_HAVE_FREETYPE=1)
  endif()
  target_compile_definitions(motionlab_render PUBLIC MOTIONLAB_HAVE_RENDERER=1)
endif()

# ---- Python ---------------------------------------------------------------
if(MOTIONLAB_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  if(NOT pybind11_DIR)
    execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
                    OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB MOTIONLAB_PY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bindings/python/src/*.cpp)
  if(NOT MOTIONLAB_RENDERER)
    list(FILTER MOTIONLAB_PY_SOURCES EXCLUDE REGEX "render")
  endif()
  pybind11_add_module(_core ${MOTIONLAB_PY_SOURCES})
  target_link_libraries(_core PRIVATE motionlab_core)
  if(MOTIONLAB_RENDERER)
    target_link_libraries(_core PRIVATE motionlab_render)
  endif()
  if(SKBUILD)
    install(TARGETS _core DESTINATION motionlab)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION motionlab/data)
  elseif(MOTIONLAB_INPLACE)
    add_custom_command(TARGET _core POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:_core> ${PROJECT_SOURCE_DIR}/bindings/python/motionlab/)
  endif()
endif()

# ---- Octave ---------------------------------------------------------------
set(MOTIONLAB_HAVE_OCTAVE OFF)
if(MOTIONLAB_OCTAVE)
  find_program(MKOCTFILE mkoctfile)
  find_program(OCTAVE_CLI octave-cli)
  if(MKOCTFILE AND OCTAVE_CLI)
    execute_process(COMMAND ${MKOCTFILE} -p OCTINCLUDEDIR OUTPUT_VARIABLE OCT_INC OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${MKOCTFILE} -p OCTLIBDIR OUTPUT_VARIABLE OCT_LIB OUTPUT_STRIP_TRAILING_WHITESPACE)
    file(GLOB MOTIONLAB_MEX_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bindings/octave/mex/*.cpp)
    if(NOT MOTIONLAB_RENDERER)
      list(FILTER MOTIONLAB_MEX_SOURCES EXCLUDE REGEX "render")
    endif()
    add_library(motionlab_mex MODULE ${MOTIONLAB_MEX_SOURCES})
    target_include_directories(motionlab_mex PRIVATE ${OCT_INC} ${OCT_INC}/..)
    target_link_directories(motionlab_mex PRIVATE ${OCT_LIB})
    target_link_libraries(motionlab_mex PRIVATE motionlab_core octinterp octave)
    if(MOTIONLAB_RENDERER)
      target_link_libraries(motionlab_mex PRIVATE motionlab_render)
    endif()
    target_compile_definitions(motionlab_mex PRIVATE MEX_DEBUG=0)
    set_target_properties(motionlab_mex PROPERTIES PREFIX "" SUFFIX ".mex"
      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/octave)
    set(MOTIONLAB_HAVE_OCTAVE ON)
  else()
    message(STATUS "motionlab: Octave not found, skipping the MEX gateway")
  endif()
endif()

# ---- tests ----------------------------------------------------------------
if(MOTIONLAB_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB MOTIONLAB_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cpp/test_*.cpp)
  foreach(src ${MOTIONLAB_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    if(name MATCHES "render" AND NOT MOTIONLAB_RENDERER)
      continue()
    endif()
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE motionlab_core GTest::gtest GTest::gtest_main)
    if(MOTIONLAB_RENDERER)
      target_link_libraries(${name} PRIVATE motionlab_render)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endforeach()
  if(MOTIONLAB_HAVE_OCTAVE)
    file(GLOB MOTIONLAB_OCT_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/octave/test_*.m)
    foreach(t ${MOTIONLAB_OCT_TESTS})
      get_filename_component(name ${t} NAME_WE)
      # --no-history: Octave 7 writes its history at exit and, where the history
      # folder is missing, prints "error: ignoring const execution_exception& ...".
      add_test(NAME octave.${name}
        COMMAND ${OCTAVE_CLI} --no-gui --no-window-system --quiet --norc --no-history
                --eval "addpath('${PROJECT_SOURCE_DIR}/bindings/octave/inst'); addpath('${CMAKE_BINARY_DIR}/octave'); addpath('${PROJECT_SOURCE_DIR}/tests/octave'); ${name}; disp('octave test passed');")
      set_tests_properties(octave.${name} PROPERTIES TIMEOUT 300)
    endforeach()
  endif()
endif()

# ---- examples (examples/: one program in C++, Python and Octave) -------------
option(MOTIONLAB_BUILD_EXAMPLES "Build examples/*.cpp; with the tests on, run them and their Python and Octave twins from ctest"
       ${MOTIONLAB_TESTS})
if(MOTIONLAB_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# ---- benchmarks (printed, never asserted) ----------------------------------
option(MOTIONLAB_BENCH "Build the C++ benchmarks in bench/" ${MOTIONLAB_TOP_LEVEL})
if(MOTIONLAB_BENCH)
  file(GLOB MOTIONLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${MOTIONLAB_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE motionlab_core)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  endforeach()
endif()

# ---- install: headers, libraries, CMake package --------------------------------
# `cmake --install build --prefix P` puts the public headers in P/include, the
# static libraries in P/lib and motionlabConfig.cmake in P/lib/cmake/motionlab,
# so another project says find_package(motionlab) and links motionlab::core
# (and motionlab::render when the renderer was built). tests/cmake_consumer is
# such a project, built by tools/check_cmake_package.sh.
if(MOTIONLAB_INSTALL)
  include(CMakePackageConfigHelpers)
  set(MOTIONLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/motionlab)
  set(MOTIONLAB_INSTALL_TARGETS motionlab_core)
  if(MOTIONLAB_RENDERER)
    list(APPEND MOTIONLAB_INSTALL_TARGETS motionlab_render)
  endif()
  install(TARGETS ${MOTIONLAB_INSTALL_TARGETS} EXPORT motionlabTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(MOTIONLAB_HEADER_FILTER)
  if(NOT MOTIONLAB_RENDERER)
    set(MOTIONLAB_HEADER_FILTER PATTERN render.hpp EXCLUDE)
  endif()
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/motionlab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          ${MOTIONLAB_HEADER_FILTER})
  install(EXPORT motionlabTargets NAMESPACE motionlab:: DESTINATION ${MOTIONLAB_CMAKE_DIR})
  # The Config file finds what the static libraries were linked against.
  set(MOTIONLAB_WITH_FREETYPE OFF)
  if(MOTIONLAB_RENDERER AND Freetype_FOUND)
    set(MOTIONLAB_WITH_FREETYPE ON)
  endif()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/motionlabConfig.cmake.in
    ${PROJECT_BINARY_DIR}/motionlabConfig.cmake INSTALL_DESTINATION ${MOTIONLAB_CMAKE_DIR})
  # 0.x: a new minor version may change the API.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/motionlabConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/motionlabConfig.cmake ${PROJECT_BINARY_DIR}/motionlabConfigVersion.cmake
          DESTINATION ${MOTIONLAB_CMAKE_DIR})
endif()

# ---- sanitizers and fuzzing (tools/sanitize.sh, tools/fuzz.sh) --------------
# MOTIONLAB_SANITIZE compiles the core with AddressSanitizer and
# UndefinedBehaviorSanitizer; the flags are PUBLIC on motionlab_core, so the
# C++ tests (and anything else linking it) get them too. MOTIONLAB_FUZZ builds
# every fuzz/fuzz_*.cpp as a libFuzzer executable (clang only) and registers a
# short fixed-budget run of each with ctest. Meant for a build with the Python
# module, the Octave gateway and the renderer off (see tools/sanitize.sh).
option(MOTIONLAB_SANITIZE "Build the core and C++ tests with ASan + UBSan" OFF)
option(MOTIONLAB_FUZZ     "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
if(MOTIONLAB_SANITIZE)
  set(MOTIONLAB_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                               -fno-omit-frame-pointer -O1 -gline-tables-only)  # line tables are enough for reports and build faster than -g
  target_compile_options(motionlab_core PUBLIC ${MOTIONLAB_SANITIZE_FLAGS})
  target_link_options(motionlab_core PUBLIC -fsanitize=address,undefined)
endif()
if(MOTIONLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOTIONLAB_FUZZ needs clang++ (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage feedback from the code under test; the harness gets the driver.
  target_compile_options(motionlab_core PRIVATE -fsanitize=fuzzer-no-link)
  set(MOTIONLAB_FUZZ_RUNS 20000 CACHE STRING "Inputs per harness in the ctest fuzz runs")
  file(GLOB MOTIONLAB_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
  foreach(src ${MOTIONLAB_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE motionlab_core)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    if(MOTIONLAB_TESTS)
      # A short run over a scratch copy of the seed corpus: the repository's
      # corpus is never written by a test.
      set(work ${CMAKE_BINARY_DIR}/fuzz-ctest/${name})
      set(seeds ${PROJECT_SOURCE_DIR}/fuzz/corpus/${name})
      set(dict ${PROJECT_SOURCE_DIR}/fuzz/${name}.dict)
      set(dict_arg "")
      if(EXISTS ${dict})
        set(dict_arg -dict=${dict})
      endif()
      add_test(NAME fuzz.${name}
        COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
                UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
                sh -c "rm -rf '${work}' && mkdir -p '${work}/corpus' && cp -R '${seeds}/.' '${work}/corpus/' && cd '${work}' && exec '$<TARGET_FILE:${name}>' ${dict_arg} -runs=${MOTIONLAB_FUZZ_RUNS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 '${work}/corpus'")
      set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
    endif()
  endforeach()
endif()
