cmake_minimum_required(VERSION 3.20)
project(hskel VERSION 0.1.0 LANGUAGES CXX)

option(HSKEL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HSKEL_BUILD_APPS "Build the hskel command-line tool" ON)
option(HSKEL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(HSKEL_WITH_CGAL "Build the optional CGAL target (GPL; isotropic remeshing)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)            # also brings SuiteSparse::CHOLMOD
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)
find_package(assimp REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nanoflann REQUIRED)
find_package(embree 3 REQUIRED)          # ray casting for bone-heat visibility (Apache-2.0)

# Warnings for our own targets only.
add_library(hskel_warnings INTERFACE)
target_compile_options(hskel_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# The library: one algorithm per file pair under src/<module>/.
file(GLOB HSKEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
list(FILTER HSKEL_SOURCES EXCLUDE REGEX ".*/src/(remesh|peer|eval|synth)/.*")
add_library(hskel ${HSKEL_SOURCES})
target_include_directories(hskel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hskel
  PUBLIC Eigen3::Eigen
  # TinyGLTF before Assimp: Assimp (through draco) carries its own, incompatible tinygltf symbols.
  PRIVATE hskel_warnings nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF assimp::assimp
          nanoflann::nanoflann Ceres::ceres embree)
if(TARGET SuiteSparse::CHOLMOD)
  target_link_libraries(hskel PRIVATE SuiteSparse::CHOLMOD)
  target_compile_definitions(hskel PRIVATE HSKEL_HAVE_CHOLMOD=1)
endif()

# Evaluation, not product: the metrics and ground-truth readers, the benchmark protocol with its data-set list,
# and the synthetic figure. Used by the CLI, the tests and the CGAL peer.
file(GLOB HSKEL_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/eval/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/synth/*.cpp)
add_library(hskel_eval STATIC ${HSKEL_EVAL_SOURCES})
target_link_libraries(hskel_eval PUBLIC hskel PRIVATE hskel_warnings nlohmann_json::nlohmann_json)

# Optional GPL target: everything that includes CGAL lives here and only here.
set(HSKEL_HAVE_CGAL OFF)
if(HSKEL_WITH_CGAL)
  find_package(CGAL QUIET)
  if(CGAL_FOUND)
    set(HSKEL_HAVE_CGAL ON)
    include(CGAL_Eigen3_support)
    file(GLOB HSKEL_CGAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/remesh/*.cpp
         ${CMAKE_CURRENT_SOURCE_DIR}/src/peer/*.cpp)
    add_library(hskel_cgal ${HSKEL_CGAL_SOURCES})
    # hskel_eval: the peer returns an eval Skeleton (mcf_skeleton.h).
    target_link_libraries(hskel_cgal PUBLIC hskel hskel_eval PRIVATE CGAL::CGAL CGAL::Eigen3_support hskel_warnings)
    target_compile_definitions(hskel_cgal PUBLIC HSKEL_HAVE_CGAL=1)
  else()
    message(STATUS "CGAL not found: the remesh command and remeshing tests are disabled")
  endif()
endif()

if(HSKEL_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  # One file per subcommand; the CGAL ones only with the CGAL target.
  file(GLOB HSKEL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
  if(NOT HSKEL_HAVE_CGAL)
    list(FILTER HSKEL_APP_SOURCES EXCLUDE REGEX ".*/apps/(remesh|mcf_skeleton|retrieve_benchmark)_command[.]cpp$")
  endif()
  add_executable(hskel_cli ${HSKEL_APP_SOURCES})
  set_target_properties(hskel_cli PROPERTIES OUTPUT_NAME hskel)
  target_link_libraries(hskel_cli PRIVATE hskel hskel_eval CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json
                        hskel_warnings)
  if(HSKEL_HAVE_CGAL)
    target_link_libraries(hskel_cli PRIVATE hskel_cgal)
  endif()
endif()

if(HSKEL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  # The fixtures shared by the test executables: test_support (analytic meshes, ../shared/data) and two_runs (the
  # runs on poses as given and remeshed). tests/ for the fixtures; src/ for the internal headers some tests check
  # directly (e.g. the Jacobians of skeleton/fit_joints_costs.h).
  add_library(hskel_test_support STATIC tests/test_support.cpp tests/skeleton/two_runs.cpp)
  target_include_directories(hskel_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(hskel_test_support PUBLIC hskel hskel_eval GTest::gtest nlohmann_json::nlohmann_json
                        Ceres::ceres PRIVATE hskel_warnings)
  if(HSKEL_HAVE_CGAL)
    target_link_libraries(hskel_test_support PUBLIC hskel_cgal)
  endif()
  target_compile_definitions(hskel_test_support PUBLIC
    HSKEL_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")
  include(GoogleTest)

  # The unit and end-to-end tests: every tests/<module>/*.cpp but the regression table and the fixtures.
  file(GLOB HSKEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*/*.cpp)
  list(FILTER HSKEL_TEST_SOURCES EXCLUDE REGEX ".*/tests/(regression/.*|skeleton/two_runs[.]cpp)$")
  if(NOT HSKEL_HAVE_CGAL)
    list(FILTER HSKEL_TEST_SOURCES EXCLUDE REGEX ".*/tests/(remesh|peer)/.*")
  endif()
  if(NOT HSKEL_BUILD_APPS)
    list(FILTER HSKEL_TEST_SOURCES EXCLUDE REGEX ".*/tests/cli/.*")
  endif()
  add_executable(hskel_tests ${HSKEL_TEST_SOURCES})
  target_link_libraries(hskel_tests PRIVATE hskel_test_support GTest::gtest_main hskel_warnings)
  if(HSKEL_BUILD_APPS)
    # tests/cli runs the built command-line tool.
    add_dependencies(hskel_tests hskel_cli)
    target_compile_definitions(hskel_tests PRIVATE HSKEL_CLI_PATH="$<TARGET_FILE:hskel_cli>")
  endif()
  gtest_discover_tests(hskel_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  if(HSKEL_BUILD_APPS)
    # The exports opened by Blender, Khronos glTF-Validator and our own reader (tests/consumers).
    add_subdirectory(tests/consumers)
  endif()

  # The end-to-end regressions on the benchmark's remeshings (tests/regression), their own executable and ctest
  # label: `ctest -L regression` runs them alone, a plain `ctest` runs them with the rest. They remesh: CGAL only.
  if(HSKEL_HAVE_CGAL)
    file(GLOB HSKEL_REGRESSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/regression/*.cpp)
    add_executable(hskel_regression_tests ${HSKEL_REGRESSION_SOURCES})
    target_link_libraries(hskel_regression_tests PRIVATE hskel_test_support GTest::gtest_main hskel_warnings)
    gtest_discover_tests(hskel_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS regression TIMEOUT 900)
    # Building hskel_tests builds these too, so that ctest finds every test it lists.
    add_dependencies(hskel_tests hskel_regression_tests)
  endif()
endif()

if(HSKEL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB HSKEL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  add_executable(hskel_bench ${HSKEL_BENCH_SOURCES})
  target_link_libraries(hskel_bench PRIVATE hskel benchmark::benchmark hskel_warnings)
  if(HSKEL_HAVE_CGAL)
    target_link_libraries(hskel_bench PRIVATE hskel_cgal)
  endif()
  target_compile_definitions(hskel_bench PRIVATE
    HSKEL_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")
endif()
