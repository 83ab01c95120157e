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
