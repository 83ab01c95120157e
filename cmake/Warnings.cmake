# cs_set_warnings(target): the project's warning set; errors when CS_WERROR is on (CI).
function(cs_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Wnon-virtual-dtor -Woverloaded-virtual)
  # GCC 12 warns falsely inside libstdc++'s string code (GCC bug 105329) at -O2 and above.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(CS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
