# The libFuzzer targets (issue 25), a project of its own so that the normal GCC build is untouched:
# clang only, built by scripts/fuzz.sh in build-fuzz/. Each target compiles just the sources of the
# reader it fuzzes, instrumented (-fsanitize=fuzzer-no-link,address,undefined); the system libraries
# (yaml-cpp, HDF5, MPI, fmt) are linked as installed, uninstrumented.
cmake_minimum_required(VERSION 3.25)
project(parallax_fuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh)")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

# Every sanitizer finding stops the run: UB is a crash, not a warning.
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# Line tables only: the reports name file and line, at a fraction of -g's compile time.
add_compile_options(-O1 -gline-tables-only ${sanitize} -fsanitize=fuzzer-no-link)
add_link_options(${sanitize})

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(MPI REQUIRED COMPONENTS C)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(TARGET yaml-cpp::yaml-cpp)
  set(yaml yaml-cpp::yaml-cpp)
else()
  set(yaml yaml-cpp)
endif()

function(fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${ROOT})
  target_compile_definitions(${name} PRIVATE PARALLAX_SOURCE_DIR="${ROOT}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# The scene reader and its --set overrides, against the solvers' option schemas as recorded in
# fuzz/solver_schemas.json (tests/validation/test_fuzz_schemas.cpp keeps it equal to the build's).
fuzz_target(fuzz_scene fuzz_scene.cpp
  ${ROOT}/core/scene.cpp ${ROOT}/core/scene_domain.cpp ${ROOT}/core/scene_flow.cpp
  ${ROOT}/core/scene_rules.cpp ${ROOT}/core/scene_solvers.cpp ${ROOT}/core/yaml_reader.cpp
  ${ROOT}/core/units.cpp ${ROOT}/core/units_scene.cpp ${ROOT}/core/options.cpp
  ${ROOT}/core/metric_names.cpp ${ROOT}/core/sweep_spec.cpp)
target_compile_definitions(fuzz_scene PRIVATE
  PARALLAX_FUZZ_SCHEMAS="${CMAKE_CURRENT_SOURCE_DIR}/solver_schemas.json")
target_link_libraries(fuzz_scene PRIVATE ${yaml} fmt::fmt Eigen3::Eigen
  nlohmann_json::nlohmann_json)

# The checkpoint reader (parallel HDF5, as the solvers open it).
fuzz_target(fuzz_checkpoint fuzz_checkpoint.cpp
  ${ROOT}/core/checkpoint.cpp ${ROOT}/core/io/h5.cpp ${ROOT}/core/parallel.cpp)
target_include_directories(fuzz_checkpoint PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(fuzz_checkpoint PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(fuzz_checkpoint PRIVATE ${HDF5_C_LIBRARIES} MPI::MPI_C fmt::fmt)

# The reference-table reader.
fuzz_target(fuzz_table fuzz_table.cpp ${ROOT}/validation/reference_data.cpp)
