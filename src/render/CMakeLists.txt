# render: pictures and plots into in-memory Cairo surfaces; the only code that knows colours.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GIF REQUIRED)
# MP4 animations (`run --animate=run.mp4`) need FFmpeg's libraries; without them, or with
# -DDISCOVERAGE_MP4=OFF, the layer builds all the same, mp4Available() is false and
# animationFormatOf("x.mp4") answers that this build has no MP4 support.
option(DISCOVERAGE_MP4 "Write MP4 animations when FFmpeg's libavcodec, libavformat and libswscale are found" ON)
set(mp4_source mp4_encoder_unavailable.cpp)
set(mp4_libs "")
# Not FFMPEG_FOUND itself: pkg_check_modules caches it, so it would outlive turning the option OFF.
set(have_mp4 OFF)
if(DISCOVERAGE_MP4)
  pkg_check_modules(FFMPEG IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
  if(FFMPEG_FOUND)
    set(have_mp4 ON)
    set(mp4_source mp4_encoder.cpp)
    set(mp4_libs PkgConfig::FFMPEG)
  else()
    message(STATUS "FFmpeg libraries not found (libavcodec-dev libavformat-dev libswscale-dev): no MP4 animations")
  endif()
else()
  message(STATUS "DISCOVERAGE_MP4 is OFF: no MP4 animations")
endif()
set(DISCOVERAGE_HAVE_MP4 ${have_mp4} CACHE INTERNAL "whether the render layer writes MP4")

discoverage_layer(render
  SOURCES
  animation_encoder.cpp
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
