# io: the only layer that touches files. Map and image formats, atomic writes.
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(discoverage_io
  atomic_file.cpp
  batch_output.cpp
  batch_report.cpp
  comparison_table.cpp
  config_yaml.cpp
  csv_line.cpp
  csv_table.cpp
  table_series.cpp
  sweep.cpp
  errors.cpp
  file_stream.cpp
  map_loader.cpp
  map_writer.cpp
  number_text.cpp
  pgm.cpp
  png.cpp
  read_file.cpp
  run_output.cpp
  run_reader.cpp
  scenario.cpp
  ros_image.cpp
  ros_map_yaml.cpp
  text_map.cpp
)
target_include_directories(discoverage_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_io
  PUBLIC discoverage::sim
  PRIVATE $<BUILD_INTERFACE:discoverage_warnings> yaml-cpp PNG::PNG nlohmann_json::nlohmann_json)
target_compile_features(discoverage_io PUBLIC cxx_std_20)
set_target_properties(discoverage_io PROPERTIES EXPORT_NAME io)
add_library(discoverage::io ALIAS discoverage_io)
