# discoverage_layer(<name> SOURCES <file>... [PUBLIC <dep>...] [PRIVATE <dep>...])
#
# One static library per layer: target discoverage_<name>, exported and aliased as
# discoverage::<name>, with the public headers of include/, C++20 for its users, and the
# project's warnings for its own sources only.
function(discoverage_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;PUBLIC;PRIVATE")
  if(ARG_UNPARSED_ARGUMENTS OR NOT ARG_SOURCES)
    message(FATAL_ERROR "discoverage_layer(${name}): expected SOURCES, PUBLIC and PRIVATE lists")
  endif()
  set(target discoverage_${name})
  add_library(${target} ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target}
    PUBLIC ${ARG_PUBLIC}
    PRIVATE $<BUILD_INTERFACE:discoverage_warnings> ${ARG_PRIVATE})
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(discoverage::${name} ALIAS ${target})
endfunction()
