# explore: exploration strategies behind one interface (include/discoverage/explore/strategy.hpp).
add_library(discoverage_explore
  coordinated_strategy.cpp
  coverage_fallback.cpp
  discoverage_strategy.cpp
  heading_objective.cpp
  mindist_strategy.cpp
  registry.cpp
)
target_include_directories(discoverage_explore PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(discoverage_explore PUBLIC discoverage::core
                                          PRIVATE $<BUILD_INTERFACE:discoverage_warnings>)
set_target_properties(discoverage_explore PROPERTIES EXPORT_NAME explore)
add_library(discoverage::explore ALIAS discoverage_explore)
