# Warnings for every Ferro target; -Werror in CI (FERRO_WERROR=ON).
add_library(ferro_warnings INTERFACE)
target_compile_options(ferro_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(FERRO_WERROR)
  target_compile_options(ferro_warnings INTERFACE -Werror)
endif()
# Sanitizers: every report is fatal (-fno-sanitize-recover), so a test or fuzz run fails on it.
if(FERRO_SANITIZE)
  target_compile_options(ferro_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -g)
  target_link_options(ferro_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
# Fuzzing: coverage instrumentation for libFuzzer in every Ferro target (fuzz/ links libFuzzer's
# main; the unit tests of the same build run without it).
if(FERRO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FERRO_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(ferro_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

# ferro_add_module(name SOURCES ... DEPS ...): one library per module, include root src/.
function(ferro_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(ferro_${name} ${ARG_SOURCES})
  add_library(ferro::${name} ALIAS ferro_${name})
  target_include_directories(ferro_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(ferro_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ferro_warnings ${ARG_PRIVATE_DEPS})
endfunction()
