# render: pictures and plots into in-memory Cairo surfaces; the only code that knows colours.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GIF REQUIRED)

discoverage_layer(render
  SOURCES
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
  PUBLIC discoverage::study
  PRIVATE PkgConfig::CAIRO GIF::GIF
)
