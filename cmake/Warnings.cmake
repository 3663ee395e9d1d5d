# Warnings for our own targets only: the system libraries' headers are not ours to fix.
function(shadelab_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
      -Wno-missing-field-initializers)  # Vulkan idiom: Info{VK_STRUCTURE_TYPE_...} zeroes the rest
  endif()
endfunction()
