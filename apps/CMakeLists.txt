find_package(CLI11 REQUIRED)
add_executable(discoverage
  discoverage/main.cpp
  discoverage/run_command.cpp
  discoverage/render_command.cpp
  discoverage/batch_command.cpp
  discoverage/report_plots.cpp
  discoverage/demo_command.cpp
  discoverage/bench_command.cpp
  discoverage/plot_command.cpp
  discoverage/generate_command.cpp
)
target_compile_definitions(discoverage PRIVATE DISCOVERAGE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                               DISCOVERAGE_VERSION="${PROJECT_VERSION}")
target_link_libraries(discoverage PRIVATE discoverage::io discoverage::render discoverage::sim CLI11::CLI11 discoverage_warnings)

# The Qt6 studio (apps/studio/): built when asked for and Qt6 Widgets is installed.
if(DISCOVERAGE_BUILD_STUDIO)
  find_package(Qt6 6.2 QUIET COMPONENTS Widgets Svg)
  if(Qt6Widgets_FOUND AND Qt6Svg_FOUND)
    add_subdirectory(studio)
  else()
    message(STATUS "discoverage-studio: Qt6 Widgets or Svg not found, not built (scripts/install-deps.sh installs them)")
  endif()
endif()
