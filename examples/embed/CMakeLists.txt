# Short programs that embed the libraries (read them to learn the API). Built with the project's
# warnings; run by ctest.

# dc_add_example(NAME SOURCE LIBS...): an executable linked against LIBS only, with the project's
# warnings (-Werror in the presets).
function(dc_add_example name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} discoverage_warnings)
endfunction()

dc_add_example(run_to_completion run_to_completion.cpp discoverage::io)
dc_add_example(step_team step_team.cpp discoverage::io)
dc_add_example(controller_from_poses controller_from_poses.cpp discoverage::control)  # no simulator
dc_add_example(custom_strategy custom_strategy.cpp discoverage::io)

if(NOT DISCOVERAGE_BUILD_TESTS)
  return()
endif()

# dc_example_test(NAME EXIT_CODE [REGEX...] -- PROGRAM [ARG...]): runs the program, checks its exit
# code and that every REGEX matches a line of its output (expect.sh).
function(dc_example_test name)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 120 LABELS examples)
endfunction()

set(office ${PROJECT_SOURCE_DIR}/data/maps/office.txt)
set(two_rooms ${PROJECT_SOURCE_DIR}/tests/data/maps/two_rooms.txt)
set(number "[0-9]+[.][0-9]+")

dc_example_test(example_run_to_completion 0
                "^status complete, [0-9]+ iterations, explored 100[.]0 %$"
                -- $<TARGET_FILE:run_to_completion> ${office})
dc_example_test(example_run_to_completion_outputs 0 "^status complete" "^wrote .*run_two_rooms/"
                -- $<TARGET_FILE:run_to_completion> ${two_rooms} run_two_rooms)
dc_example_test(example_run_to_completion_usage 2 "^usage: .*run_to_completion MAP"
                -- $<TARGET_FILE:run_to_completion>)
dc_example_test(example_run_to_completion_bad_map 2 "^error: .*no_such_map[.]txt"
                -- $<TARGET_FILE:run_to_completion> no_such_map.txt)
dc_example_test(example_step_team 0
                "^iteration 1 robot 0: explore heading -?${number} rad, goal [(]${number}, ${number}[)] m"
                "^iteration 4 robot 2: "
                -- $<TARGET_FILE:step_team> ${office} 4)
dc_example_test(example_step_team_bad_count 2 "ITERATIONS must be a whole number"
                -- $<TARGET_FILE:step_team> ${office} many)
dc_example_test(example_controller_from_poses 0
                "^first decision:$"
                "^  explore heading -?${number} rad, goal [(]${number}, ${number}[)] m, step 0[.]05 m$"
                "^after the map update:$"
                "^  cover heading "  # the update leaves robot 0 without frontier in its cell
                "^unicycle robots facing [+]y:$" "^  explore heading .* m, turn -?${number} rad$"
                -- $<TARGET_FILE:controller_from_poses>)
dc_example_test(example_custom_strategy 0 "^status complete" "\"name\": \"eastward\""
                "\"distance_weight\": 0[.]5" -- $<TARGET_FILE:custom_strategy> ${two_rooms})
dc_example_test(example_custom_strategy_usage 2 "^usage: " -- $<TARGET_FILE:custom_strategy>)
