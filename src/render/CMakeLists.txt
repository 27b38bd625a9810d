# render: pictures and plots into in-memory Cairo surfaces; the only code that knows colours.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GIF REQUIRED)
# MP4 animations (`run --animate=run.mp4`) need FFmpeg's libraries; without them the layer builds
# all the same and mp4Available() is false.
option(DISCOVERAGE_MP4 "Write MP4 animations when FFmpeg's libavcodec, libavformat and libswscale are found" ON)
set(mp4_source mp4_encoder_unavailable.cpp)
set(mp4_libs "")
if(DISCOVERAGE_MP4)
  pkg_check_modules(FFMPEG IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
  if(FFMPEG_FOUND)
    set(mp4_source mp4_encoder.cpp)
    set(mp4_libs PkgConfig::FFMPEG)
  else()
    message(STATUS "FFmpeg libraries not found (libavcodec-dev libavformat-dev libswscale-dev): no MP4 animations")
  endif()
endif()
set(DISCOVERAGE_HAVE_MP4 ${FFMPEG_FOUND} CACHE INTERNAL "whether the render layer writes MP4")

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
  ${mp4_source}
  plot.cpp
  report_figures.cpp
  scenes.cpp
  star_picture.cpp
  PUBLIC discoverage::study
  PRIVATE PkgConfig::CAIRO GIF::GIF ${mp4_libs}
)
