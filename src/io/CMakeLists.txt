# io: the only layer that touches files, in two targets so that loading a map needs no simulator.
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)

# maps: map and image formats (ROS map_server YAML + PGM/PNG, text maps) and the file primitives
# every io target uses (whole-file reads, atomic writes, CSV tables). Needs only core.
add_library(discoverage_maps
  atomic_file.cpp
  csv_line.cpp
  csv_table.cpp
  errors.cpp
  file_stream.cpp
  map_loader.cpp
  map_writer.cpp
  number_text.cpp
  pgm.cpp
  png.cpp
  read_file.cpp
  ros_image.cpp
  ros_map_yaml.cpp
  table_series.cpp
  text_map.cpp
)
target_include_directories(discoverage_maps PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_maps
  PUBLIC discoverage::core
  PRIVATE $<BUILD_INTERFACE:discoverage_warnings> yaml-cpp PNG::PNG)
target_compile_features(discoverage_maps PUBLIC cxx_std_20)
set_target_properties(discoverage_maps PROPERTIES EXPORT_NAME maps)
add_library(discoverage::maps ALIAS discoverage_maps)

# io: scenario and sweep files, run outputs and batch results (reads and writes configurations).
add_library(discoverage_io
  batch_output.cpp
  batch_report.cpp
  comparison_table.cpp
  config_yaml.cpp
  run_output.cpp
  run_reader.cpp
  scenario.cpp
  sweep.cpp
)
target_include_directories(discoverage_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_io
  PUBLIC discoverage::maps discoverage::study
  PRIVATE $<BUILD_INTERFACE:discoverage_warnings> yaml-cpp nlohmann_json::nlohmann_json)
target_compile_features(discoverage_io PUBLIC cxx_std_20)
set_target_properties(discoverage_io PROPERTIES EXPORT_NAME io)
add_library(discoverage::io ALIAS discoverage_io)
