# Short programs that embed the libraries (read them to learn the API), and the example of
# docs/library.md compiled as it stands there. Built with the project's warnings; run by ctest.
include(${CMAKE_CURRENT_SOURCE_DIR}/cpp_block.cmake)

# dc_add_example(NAME SOURCE LIBS...): an executable linked against LIBS only, with the project's
# warnings (-Werror in the presets).
function(dc_add_example name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} discoverage_warnings)
endfunction()

dc_add_example(run_to_completion run_to_completion.cpp discoverage::io)
dc_add_example(step_team step_team.cpp discoverage::sim discoverage::maps)  # no io
dc_add_example(controller_from_poses controller_from_poses.cpp discoverage::control)  # no simulator
dc_add_example(custom_strategy custom_strategy.cpp discoverage::io)

# The guide's first ```cpp block, extracted at configure time (an edit of the guide re-runs CMake),
# so the build fails when the example printed in docs/library.md stops compiling.
set(dc_guide ${PROJECT_SOURCE_DIR}/docs/library.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dc_guide})
dc_first_cpp_block(${dc_guide} dc_guide_example dc_guide_line)
# #line: compiler messages point into docs/library.md.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/library_md_example.cpp.new
     "#line ${dc_guide_line} \"${dc_guide}\"\n${dc_guide_example}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/library_md_example.cpp.new
               ${CMAKE_CURRENT_BINARY_DIR}/library_md_example.cpp COPYONLY)  # touched on change only
dc_add_example(library_md_example ${CMAKE_CURRENT_BINARY_DIR}/library_md_example.cpp
               discoverage::sim discoverage::maps)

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
dc_example_test(library_md_example 0 "^complete after [0-9]+ iterations"
                -- $<TARGET_FILE:library_md_example> ${office})
add_test(NAME readme_excerpt_of_library_md
         COMMAND ${CMAKE_COMMAND} -DEXCERPT=${PROJECT_SOURCE_DIR}/README.md -DSOURCE=${dc_guide}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_excerpt.cmake)
set_tests_properties(readme_excerpt_of_library_md PROPERTIES TIMEOUT 30 LABELS examples)
