# One test program per part of the tree; each starts PETSc/MPI through tests/main.cpp.
add_library(parallax_test_main STATIC main.cpp)
target_link_libraries(parallax_test_main PUBLIC parallax_core GTest::gtest)
target_compile_definitions(parallax_test_main PUBLIC
  PARALLAX_BINARY="$<TARGET_FILE:parallax>" PARALLAX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# A test program from the sources under tests/<dir>, linked with the libraries after it.
function(parallax_test_executable name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE parallax_test_main ${ARGN})
    add_dependencies(${name} parallax)
  endif()
endfunction()

function(parallax_test_program name dir)
  parallax_test_executable(${name} ${dir} ${ARGN})
  if(NOT TARGET ${name})
    return()
  endif()
  # One CTest entry per program: every process pays MPI's start-up once, not once per test.
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 1800)
endfunction()

# A test program in two CTest entries, the tests matching `filter` (entry `name.part`) and the rest
# (`name.rest`), so that CTest runs a long part beside the others.
function(parallax_split_test_program name dir filter part)
  parallax_test_executable(${name} ${dir} ${ARGN})
  if(NOT TARGET ${name})
    return()
  endif()
  add_test(NAME ${name}.${part} COMMAND ${name} --gtest_color=no --gtest_filter=${filter}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  add_test(NAME ${name}.rest COMMAND ${name} --gtest_color=no --gtest_filter=-${filter}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${name}.${part} ${name}.rest PROPERTIES TIMEOUT 1800)
endfunction()

parallax_test_program(test_core core)
parallax_test_program(test_validation validation parallax_validation)
parallax_test_program(test_eulerian eulerian parallax_eulerian parallax_validation)

# The DFG cylinder scenes: the steady scene's three levels, and the rest.
parallax_split_test_program(test_eulerian_bodies eulerian_bodies *Dfg2d1* steady
                            parallax_eulerian parallax_validation)
# The label solver: the 100-period run at kA = 0.6 (about 6 min on one core), and the rest.
parallax_split_test_program(test_lagrangian lagrangian *HundredPeriodsAtSix* steep
                            parallax_lagrangian parallax_validation)
parallax_test_program(test_sph sph parallax_sph parallax_validation)
parallax_test_program(test_app app parallax_validation)

# Source form: the column limit and formatting of .clang-format (STYLE.md §9).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME style.clang_format
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${PARALLAX_ROOT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
endif()

# The quick validation report: every scene's checks at the CI-sized levels; fails when one fails.
add_test(NAME report.quick
  COMMAND parallax report --quick --out ${CMAKE_BINARY_DIR}/report-quick
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
# The longest entry (every scene's quick levels in turn, the SPH cylinders among them): started
# first, so that the others share the second core beside it rather than wait for it at the end.
set_tests_properties(report.quick PROPERTIES TIMEOUT 1800 COST 10000)

# Where ParaView is installed (python3-paraview; not a dependency): open the exact solver's outputs.
find_program(PVPYTHON pvpython)
if(PVPYTHON)
  set(pv_runs ${CMAKE_BINARY_DIR}/paraview-runs)
  add_test(NAME paraview.open_fields
    COMMAND sh -c "'$<TARGET_FILE:parallax>' run '${PARALLAX_ROOT}/validation/cases/gerstner-deep.yaml' --solver exact -q --out '${pv_runs}/labels' && '$<TARGET_FILE:parallax>' run '${PARALLAX_ROOT}/validation/cases/taylor-green-2d.yaml' --solver exact -q --out '${pv_runs}/grid' && '${PVPYTHON}' --force-offscreen-rendering '${CMAKE_CURRENT_SOURCE_DIR}/paraview/open_fields.py' vtkStructuredGrid:velocity+pressure+jacobian:${pv_runs}/labels vtkRectilinearGrid:velocity+pressure:${pv_runs}/grid")
endif()

# Gerstner's wave's linear stability (validation/scripts/gerstner_stability.py) against the label
# solver's own growth at kA = 0.9; needs python3-numpy, which scripts/install-deps.sh installs.
if(PARALLAX_PYTHON)
  add_test(NAME lagrangian.linear_stability
    COMMAND ${PARALLAX_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lagrangian/linear_stability.py
            $<TARGET_FILE:parallax> ${PARALLAX_ROOT} ${CMAKE_BINARY_DIR}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(lagrangian.linear_stability PROPERTIES TIMEOUT 900)
endif()

# Killed runs (issue 25, scripts/kill-harness.py): every solver on a short scene with many small
# checkpoints, SIGKILLed at random moments (some inside a checkpoint write) and restarted with
# --restart until it ends; fields and XDMF readable after each kill, the final summary.json equal
# to an uninterrupted run's bitwise (wall-clock entries aside). Here three kills per solver on
# half-length runs (--quick, the seed fixed); the script's default, 30 per solver on the full
# runs, is the campaign whose figures the issue's note gives.
if(PARALLAX_PYTHON)
  add_test(NAME faults.kill_restart
    COMMAND ${PARALLAX_PYTHON} ${PARALLAX_ROOT}/scripts/kill-harness.py --kills 3 --seed 1 --quick
            --parallax $<TARGET_FILE:parallax> --work ${CMAKE_BINARY_DIR}/kill-harness
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(faults.kill_restart PROPERTIES TIMEOUT 600)
endif()

# Fuzzing (issue 25, scripts/fuzz.sh): builds the libFuzzer targets with clang in build-fuzz/ (the
# scene, checkpoint and reference-table readers only, about a minute on two cores) and runs each
# for PARALLAX_FUZZ_SECONDS from its seed corpus; fails on any crash, leak, timeout or UB. The
# 10-minute campaigns are the script's default.
find_program(PARALLAX_CLANGXX clang++)
set(PARALLAX_FUZZ_SECONDS 60 CACHE STRING "seconds per target of the fuzz.smoke test")
if(PARALLAX_CLANGXX)
  add_test(NAME fuzz.smoke
    COMMAND ${PARALLAX_ROOT}/scripts/fuzz.sh --seconds ${PARALLAX_FUZZ_SECONDS}
            fuzz_scene fuzz_checkpoint fuzz_table
    WORKING_DIRECTORY ${PARALLAX_ROOT})
  set_tests_properties(fuzz.smoke PROPERTIES TIMEOUT 1200 COST 5000)
endif()
