# The studio's QtTest suite: the document model, its undo commands, the main window (off screen),
# and the equality of what the studio runs with `discoverage run`.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(studio_tests studio_test.cpp)
target_link_libraries(studio_tests PRIVATE discoverage_studio_lib Qt6::Test discoverage_warnings)
set_target_properties(studio_tests PROPERTIES AUTOMOC ON)
target_compile_definitions(studio_tests PRIVATE
  DISCOVERAGE_CLI="$<TARGET_FILE:discoverage>"
  DISCOVERAGE_STUDIO="$<TARGET_FILE:discoverage-studio>")
add_dependencies(studio_tests discoverage discoverage-studio)
add_test(NAME studio_tests COMMAND studio_tests)
set_tests_properties(studio_tests PROPERTIES TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_DISABLE_STACK_DUMP=1")
