# Fuzz targets, one a file (<name>_fuzz.cpp), each exercising one reader or one computation.
# docs/robustness.md ("Fuzzing") says what each takes and how to run them.
#
#   replay_<name>   always built with the tests (gcc is fine): replay_main.cpp feeds every file of
#                   the folders it is given to the target; ctest runs it over corpus/<name>/ and
#                   regressions/<name>/ (label "fuzz").
#   fuzz_<name>     with SEATSIM_FUZZ=ON and clang: the libFuzzer executable (scripts/fuzz.sh).
add_library(seatsim_fuzz_files STATIC fuzz_files.cpp)
target_include_directories(seatsim_fuzz_files PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(seatsim_fuzz_files PRIVATE -Wall -Wextra -Wpedantic)

# seatsim_fuzz_target(NAME DEPS ...): replay_NAME (with the tests) and fuzz_NAME (SEATSIM_FUZZ).
function(seatsim_fuzz_target NAME)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  if(SEATSIM_BUILD_TESTS)
    add_executable(replay_${NAME} ${NAME}_fuzz.cpp replay_main.cpp)
    target_link_libraries(replay_${NAME} PRIVATE seatsim_fuzz_files ${ARG_DEPS})
    target_compile_options(replay_${NAME} PRIVATE -Wall -Wextra -Wpedantic)
    add_test(NAME fuzz_replay_${NAME}
             COMMAND replay_${NAME} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${NAME} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${NAME})
    set_tests_properties(fuzz_replay_${NAME} PROPERTIES LABELS fuzz)
  endif()
  if(SEATSIM_FUZZ)
    add_executable(fuzz_${NAME} ${NAME}_fuzz.cpp)
    target_link_libraries(fuzz_${NAME} PRIVATE seatsim_fuzz_files ${ARG_DEPS})
    target_link_options(fuzz_${NAME} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

seatsim_fuzz_target(deck      DEPS seatsim_deck seatsim_solver)
seatsim_fuzz_target(csv       DEPS seatsim_testdata)
seatsim_fuzz_target(isomme    DEPS seatsim_testdata)
seatsim_fuzz_target(iso18571  DEPS seatsim_testdata)
