# render: pictures and plots into in-memory Cairo surfaces; the only code that knows colours.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GIF REQUIRED)

add_library(discoverage_render
  canvas.cpp
  chart.cpp
  colours.cpp
  figures.cpp
  gif_encoder.cpp
  image.cpp
  nice_number.cpp
  map_picture.cpp
  plot.cpp
  report_figures.cpp
  scenes.cpp
  star_picture.cpp
)
target_include_directories(discoverage_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_render
  PUBLIC discoverage::study
  PRIVATE $<BUILD_INTERFACE:discoverage_warnings> PkgConfig::CAIRO GIF::GIF)
target_compile_features(discoverage_render PUBLIC cxx_std_20)
set_target_properties(discoverage_render PROPERTIES EXPORT_NAME render)
add_library(discoverage::render ALIAS discoverage_render)
