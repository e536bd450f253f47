# Warnings on for every tbeam target; sanitizers behind TBEAM_SANITIZE.
add_library(tbeam_options INTERFACE)
target_compile_options(tbeam_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(TBEAM_SANITIZE)
  target_compile_options(tbeam_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(tbeam_options INTERFACE -fsanitize=address,undefined)
endif()
