cmake_minimum_required(VERSION 3.20)
project(rockdem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Used by the calibration driver (issue 3); found now so the whole stack installs at once.
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(GTest REQUIRED)

# The commit stamp of results (provenance) is taken at build time, not at configure time: a
# build folder configured once and rebuilt after later commits would otherwise name the old one.
set(ROCKDEM_COMMIT_HEADER ${CMAKE_BINARY_DIR}/generated/rockdem_commit.hpp)
add_custom_target(rockdem_commit_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${ROCKDEM_COMMIT_HEADER}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_commit_header.cmake
  BYPRODUCTS ${ROCKDEM_COMMIT_HEADER}
  COMMENT "Commit stamp")

set(ROCKDEM_WARNINGS -Wall -Wextra)

# A separate build folder checks memory and undefined behaviour (make sanitize) and fuzzes the
# readers (make fuzz); see docs/reliability.md.
option(ROCKDEM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROCKDEM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(ROCKDEM_SANITIZE)
  # The null, alignment, vptr and object-size checks guard every `this`, so the inliner
  # refused Eigen's small helpers and the suite ran 10x slower; ASan still catches bad pointers.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment,vptr,object-size
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ROCKDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROCKDEM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
endif()

add_library(rockdem_kernel STATIC
  kernel/particles.cpp
  kernel/neighbor_list.cpp
  kernel/time_step.cpp
  kernel/time_step_spectral.cpp
  kernel/simulation_options.cpp
  kernel/simulation.cpp
  kernel/simulation_anchors.cpp
  kernel/simulation_time_step.cpp
  kernel/simulation_state.cpp
  kernel/tool_mesh.cpp
  kernel/tool_shapes.cpp
  kernel/bond_lanes_avx.cpp
  kernel/contact_lanes_avx.cpp)
# The AVX forms of the bond and contact lanes, chosen at run time (kernel/bond_lanes_avx.hpp,
# kernel/contact_lanes_avx.hpp); -mavx without -mfma keeps every lane's result the scalar law's,
# bit for bit.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(kernel/bond_lanes_avx.cpp kernel/contact_lanes_avx.cpp
                              PROPERTIES COMPILE_OPTIONS -mavx)
endif()
target_include_directories(rockdem_kernel PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rockdem_kernel PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(rockdem_kernel PRIVATE ${ROCKDEM_WARNINGS})

add_library(rockdem_io STATIC
  io/units.cpp
  io/config_node.cpp
  io/atomic_file.cpp
  io/particle_snapshot.cpp
  io/plot.cpp
  io/stl_file.cpp
  io/mesh_snapshot.cpp
  io/checkpoint_file.cpp
  io/content_hash.cpp)
target_include_directories(rockdem_io PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rockdem_io PUBLIC rockdem_kernel yaml-cpp hdf5::hdf5_cpp hdf5::hdf5)
target_compile_options(rockdem_io PRIVATE ${ROCKDEM_WARNINGS})

add_library(rockdem_calibrate STATIC
  calibrate/packing_random.cpp
  calibrate/packing_lattice.cpp
  calibrate/packing_file.cpp
  calibrate/packing_cache.cpp
  calibrate/specimen.cpp
  calibrate/lab_config.cpp
  calibrate/lab_measure.cpp
  calibrate/lab_scene.cpp
  calibrate/lab_ucs.cpp
  calibrate/lab_brazilian.cpp
  calibrate/lab_notch.cpp
  calibrate/lab_triaxial.cpp
  calibrate/lab_report.cpp
  calibrate/scaling.cpp
  calibrate/target.cpp
  calibrate/journal.cpp
  calibrate/calibration_setup.cpp
  calibrate/probe.cpp
  calibrate/balanced_runs.cpp
  calibrate/response_model.cpp
  calibrate/calibration.cpp
  calibrate/paired_change.cpp
  calibrate/verification_noise.cpp
  calibrate/elastic_packings.cpp
  calibrate/params_file.cpp
  calibrate/calibration_report.cpp)
target_include_directories(rockdem_calibrate PUBLIC ${CMAKE_SOURCE_DIR}
                                                    ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rockdem_calibrate PUBLIC rockdem_io ${NLOPT_LIBRARIES} Ceres::ceres)
target_compile_definitions(rockdem_calibrate PUBLIC ROCKDEM_VERSION="${PROJECT_VERSION}")
add_dependencies(rockdem_calibrate rockdem_commit_header)
target_compile_options(rockdem_calibrate PRIVATE ${ROCKDEM_WARNINGS})

add_library(rockdem_cutting STATIC
  cutting/cut_config.cpp
  cutting/cut_scene.cpp
  cutting/block_boundary.cpp
  cutting/chips.cpp
  cutting/damage_zone.cpp
  cutting/cut_run.cpp
  cutting/analytical.cpp
  cutting/cut_report.cpp)
target_include_directories(rockdem_cutting PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rockdem_cutting PUBLIC rockdem_calibrate)
target_compile_options(rockdem_cutting PRIVATE ${ROCKDEM_WARNINGS})

add_executable(rockdem app/main.cpp app/cli.cpp app/calibrate_commands.cpp app/kernel_bench.cpp
               app/stability_sweep.cpp app/cut_command.cpp)
target_link_libraries(rockdem PRIVATE rockdem_cutting)
target_compile_options(rockdem PRIVATE ${ROCKDEM_WARNINGS})

enable_testing()
add_library(rockdem_fuzz_inputs STATIC tests/fuzz/fuzz_inputs.cpp)
target_link_libraries(rockdem_fuzz_inputs PUBLIC rockdem_cutting)
target_compile_options(rockdem_fuzz_inputs PRIVATE ${ROCKDEM_WARNINGS})
if(ROCKDEM_FUZZ)
  # Coverage guidance only where input is parsed and checked: instrumenting every Eigen helper
  # as well made the sanitized test suite 30x slower.
  set_source_files_properties(io/config_node.cpp io/units.cpp io/stl_file.cpp
    kernel/tool_mesh.cpp calibrate/packing_file.cpp calibrate/lab_config.cpp
    calibrate/target.cpp calibrate/params_file.cpp cutting/cut_config.cpp
    tests/fuzz/fuzz_inputs.cpp PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  foreach(target config packing stl)
    add_executable(fuzz_${target} tests/fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE rockdem_fuzz_inputs)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

add_executable(rockdem_tests
  tests/test_units.cpp
  tests/test_config_errors.cpp
  tests/test_two_particle.cpp
  tests/test_boundary.cpp
  tests/test_slit.cpp
  tests/test_bond_lanes.cpp
  tests/test_contact_lanes.cpp
  tests/test_time_step.cpp
  tests/test_time_step_spectral.cpp
  tests/test_lattice.cpp
  tests/test_triaxial.cpp
  tests/test_packing.cpp
  tests/test_lab.cpp
  tests/test_lab_notch.cpp
  tests/test_case_sandstone.cpp
  tests/test_scaling.cpp
  tests/test_target.cpp
  tests/test_rolling.cpp
  tests/test_flat_joint.cpp
  tests/test_calibration.cpp
  tests/test_probe.cpp
  tests/test_balanced_runs.cpp
  tests/test_shipped_params.cpp
  tests/test_verify_rate.cpp
  tests/test_verification_noise.cpp
  tests/test_elastic_packings.cpp
  tests/test_energy.cpp
  tests/test_skips.cpp
  tests/test_bench.cpp
  tests/test_tool.cpp
  tests/test_cut.cpp
  tests/test_case_cutting.cpp
  tests/test_fuzz_regressions.cpp
  tests/test_bad_inputs.cpp
  tests/test_restart.cpp
  tests/test_resume.cpp)
target_link_libraries(rockdem_tests PRIVATE rockdem_fuzz_inputs GTest::gtest_main)
target_compile_options(rockdem_tests PRIVATE ${ROCKDEM_WARNINGS})
# Scratch folders live in the build tree, so two clones (or a release and a sanitized build)
# testing at once on one machine do not delete each other's files.
target_compile_definitions(rockdem_tests PRIVATE ROCKDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                 ROCKDEM_BINARY="$<TARGET_FILE:rockdem>"
                                                 ROCKDEM_TEST_SCRATCH="${CMAKE_BINARY_DIR}/test-scratch")
add_dependencies(rockdem_tests rockdem)
include(GoogleTest)
# gtest_discover_tests passes only the first entry of a list-valued ENVIRONMENT on to the
# tests (the rest were silently dropped until stop 12), so it carries one: the packing cache.
# The thread count (one OpenMP thread per test, since ctest runs them side by side) and the
# sanitizer options are set by the Makefile's test and sanitize targets (TEST_ENV).
gtest_discover_tests(rockdem_tests DISCOVERY_TIMEOUT 120 PROPERTIES ENVIRONMENT
                     "ROCKDEM_CACHE=${CMAKE_BINARY_DIR}/test-cache")
