# CS_SANITIZE=ON builds everything with AddressSanitizer and UBSan; UB aborts instead of warning.
if(CS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
