# Install rules: the headers, the static library of each layer with a CMake package
# (find_package(discoverage CONFIG) gives discoverage::core, ::explore, ::control, ::sim, ::study, ::maps, ::io, ::render) and a
# pkg-config file, plus the command line program and its bundled maps and scenarios.
include(CMakePackageConfigHelpers)

set(DISCOVERAGE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/discoverage)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/discoverage DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS discoverage_core discoverage_explore discoverage_control discoverage_sim
                discoverage_study discoverage_maps discoverage_io discoverage_render
        EXPORT discoverageTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT discoverageTargets NAMESPACE discoverage:: DESTINATION ${DISCOVERAGE_CMAKE_DIR})

# The libraries are static, so their private dependencies are link dependencies of every consumer:
# discoverageConfig.cmake finds them before it defines the targets.
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/discoverageConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/discoverageConfig.cmake
                              INSTALL_DESTINATION ${DISCOVERAGE_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/discoverageConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/discoverageConfig.cmake
              ${PROJECT_BINARY_DIR}/discoverageConfigVersion.cmake
        DESTINATION ${DISCOVERAGE_CMAKE_DIR})

# discoverage.pc finds its prefix from where it lies (${pcfiledir}), so that it stays right under
# `cmake --install --prefix` and DESTDIR.
file(RELATIVE_PATH DISCOVERAGE_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig
     ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" DISCOVERAGE_PC_TO_PREFIX "${DISCOVERAGE_PC_TO_PREFIX}")
foreach(dir LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    set(DISCOVERAGE_PC_${dir} "${CMAKE_INSTALL_${dir}}")
  else()
    set(DISCOVERAGE_PC_${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
  endif()
endforeach()
set(DISCOVERAGE_PC_MP4_REQUIRES "")
if(DISCOVERAGE_HAVE_MP4)
  set(DISCOVERAGE_PC_MP4_REQUIRES " libavcodec libavformat libswscale libavutil")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/discoverage.pc.in ${PROJECT_BINARY_DIR}/discoverage.pc
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/discoverage.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The program reads its bundled data from DISCOVERAGE_DATA_DIR (environment) or else from the
# source tree it was built in.
install(TARGETS discoverage RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/discoverage)
