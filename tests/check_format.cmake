# Fails when a C++ source differs from what clang-format makes of it (STYLE.md §9).
file(GLOB_RECURSE files ${ROOT}/core/*.h ${ROOT}/core/*.cpp ${ROOT}/eulerian/*.h ${ROOT}/eulerian/*.cpp
     ${ROOT}/lagrangian/*.h ${ROOT}/lagrangian/*.cpp ${ROOT}/sph/*.h ${ROOT}/sph/*.cpp
     ${ROOT}/validation/*.h ${ROOT}/validation/*.cpp ${ROOT}/app/*.h ${ROOT}/app/*.cpp
     ${ROOT}/tests/*.h ${ROOT}/tests/*.cpp ${ROOT}/fuzz/*.h ${ROOT}/fuzz/*.cpp)
# One clang-format process for all files; its diagnostics name the files that differ.
execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run --Werror ${files}
                WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE rc ERROR_VARIABLE diagnostics OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "[^\n]*:[0-9]+:[0-9]+: error: code should be clang-formatted" lines
         "${diagnostics}")
  set(bad "")
  foreach(line ${lines})
    string(REGEX REPLACE ":[0-9]+:[0-9]+: error.*" "" file "${line}")
    list(APPEND bad ${file})
  endforeach()
  list(REMOVE_DUPLICATES bad)
  string(REPLACE ";" "\n  " bad "${bad}")
  message(FATAL_ERROR "not clang-formatted (run: clang-format -i FILE):\n  ${bad}")
endif()
