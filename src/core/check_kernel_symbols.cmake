# Checks that the vector search kernels' objects share no code with the rest of the program:
# every symbol they define is local, or data, or one of their entry points in namespace
# dc::detail::octile::avx512 / avx2 (src/core/octile_kernel.hpp says why).
# Usage: cmake -DNM=<nm> -DOBJECTS=<object>|<object>|... -P check_kernel_symbols.cmake
string(REPLACE "|" ";" objects "${OBJECTS}")
set(checked 0)
foreach(object IN LISTS objects)
  if(NOT object MATCHES "geodesic_kernel_(avx512|avx2)\\.cpp\\.o(bj)?$")
    continue()
  endif()
  set(kernel "${CMAKE_MATCH_1}")
  math(EXPR checked "${checked} + 1")
  execute_process(COMMAND "${NM}" -C --defined-only "${object}"
                  OUTPUT_VARIABLE symbols RESULT_VARIABLE status ERROR_VARIABLE error)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "check_kernel_symbols: ${NM} failed on ${object}: ${error}")
  endif()
  string(REPLACE "\n" ";" lines "${symbols}")
  set(shared "")
  foreach(line IN LISTS lines)
    # "<address> <type> <name>"; code: T global, W / w weak, i indirect (ifunc).
    if(NOT line MATCHES "^[0-9a-fA-F]* ([A-Za-z]) (.*)$")
      continue()
    endif()
    set(type "${CMAKE_MATCH_1}")
    set(name "${CMAKE_MATCH_2}")
    if(type MATCHES "^[Wwi]$" OR (type STREQUAL "T" AND NOT name MATCHES "^dc::detail::octile::${kernel}::"))
      string(APPEND shared "\n  ${type} ${name}")
    endif()
  endforeach()
  if(shared)
    message(FATAL_ERROR "check_kernel_symbols: ${object} defines code the linker may share with "
                        "code for other CPUs (see src/core/octile_kernel.hpp):${shared}")
  endif()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "check_kernel_symbols: no vector kernel among the objects: ${OBJECTS}")
endif()
