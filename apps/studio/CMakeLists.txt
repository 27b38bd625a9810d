# discoverage-studio: the interactive Qt6 Widgets program (issue 18). Wiring only: the simulation,
# the fields and the pictures all come from the libraries; this directory holds the document model,
# the widgets and the undo commands.
set(CMAKE_AUTOMOC ON)

# Everything but main(), so that the QtTest suite (tests/studio) drives the same code.
add_library(discoverage_studio_lib STATIC
  document.cpp
  frame.cpp
  commands.cpp
  map_view.cpp
  parameter_panel.cpp
  main_window.cpp
)
target_include_directories(discoverage_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(discoverage_studio_lib PUBLIC DISCOVERAGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(discoverage_studio_lib PUBLIC discoverage::io discoverage::render discoverage::sim
                                                    Qt6::Widgets Qt6::Svg
                                             PRIVATE discoverage_warnings)

add_executable(discoverage-studio main.cpp)
target_link_libraries(discoverage-studio PRIVATE discoverage_studio_lib discoverage_warnings)
install(TARGETS discoverage-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
