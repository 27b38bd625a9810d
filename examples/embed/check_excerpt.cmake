# The first ```cpp block of EXCERPT (README.md) must appear word for word, indentation aside, inside
# the first ```cpp block of SOURCE (docs/library.md), which the build compiles and ctest runs.
# Usage: cmake -DEXCERPT=README.md -DSOURCE=docs/library.md -P check_excerpt.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cpp_block.cmake)
dc_first_cpp_block("${EXCERPT}" excerpt)
dc_first_cpp_block("${SOURCE}" source)
# Leading blanks of every line are left out on both sides: an excerpt may be dedented.
string(REGEX REPLACE "(^|\n)[ \t]+" "\\1" excerpt_words "${excerpt}")
string(REGEX REPLACE "(^|\n)[ \t]+" "\\1" source_words "${source}")
string(FIND "\n${source_words}" "\n${excerpt_words}" at)  # whole lines only
if(at EQUAL -1)
  message(FATAL_ERROR "The ```cpp block of ${EXCERPT} is no longer an excerpt of the first one in "
                      "${SOURCE}; copy the lines from there. The excerpt:\n${excerpt}")
endif()
message(STATUS "${EXCERPT}: its ```cpp block is an excerpt of ${SOURCE}")
