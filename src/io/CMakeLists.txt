# io: the only layer that touches files, in two targets so that loading a map needs no simulator.
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)

# maps: map and image formats (ROS map_server YAML + PGM/PNG, text maps) and the file primitives
# every io target uses (whole-file reads, atomic writes, CSV tables). Needs only core.
discoverage_layer(maps
  SOURCES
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
  PUBLIC discoverage::core
  PRIVATE yaml-cpp PNG::PNG
)

# io: scenario and sweep files, run outputs and batch results (reads and writes configurations).
discoverage_layer(io
  SOURCES
  batch_output.cpp
  batch_report.cpp
  comparison_table.cpp
  config_yaml.cpp
  memory_budget.cpp
  run_options.cpp
  run_output.cpp
  run_reader.cpp
  scenario.cpp
  sweep.cpp
  PUBLIC discoverage::maps discoverage::study
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json
)
