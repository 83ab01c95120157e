# CS_SANITIZE=ON builds everything with AddressSanitizer and UBSan; UB aborts instead of warning.
if(CS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The instrumentation confuses GCC's flow analysis into false maybe-uninitialized
  # warnings inside libstdc++; the plain build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(CS_LIBFUZZER)
  if(NOT CS_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CS_LIBFUZZER needs clang and CS_SANITIZE=ON (CC=clang CXX=clang++)")
  endif()
  # Coverage feedback for libFuzzer from every library a target reaches; the programs that
  # are not fuzz targets link the sanitizer runtime's empty callbacks.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# cs_light_optimisation(target OPT): compiles a target whose own code does little work (the
# programs' option parsing, the tests' checks) at OPT under the sanitizers, where -O2
# triples the compile time of such template-heavy code; the libraries keep -O2.
function(cs_light_optimisation target opt)
  if(CS_SANITIZE)
    target_compile_options(${target} PRIVATE ${opt})
  endif()
endfunction()
