# explore: exploration strategies behind one interface (include/discoverage/explore/strategy.hpp).
add_library(discoverage_explore
  coordinated_strategy.cpp
  coverage_fallback.cpp
  discoverage_strategy.cpp
  heading_objective.cpp
  mindist_strategy.cpp
  registry.cpp
)
target_include_directories(discoverage_explore PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(discoverage_explore PUBLIC discoverage::core PRIVATE discoverage_warnings)
add_library(discoverage::explore ALIAS discoverage_explore)
