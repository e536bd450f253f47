# Warnings on for every tbeam target; sanitizers behind TBEAM_SANITIZE.
add_library(tbeam_options INTERFACE)
target_compile_options(tbeam_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(TBEAM_SANITIZE)
  # ASan + UBSan on every tbeam target (libraries, tbeam, tests). A UB report
  # is fatal (-fno-sanitize-recover), so a test cannot pass over one; -g1
  # (line tables) gives file:line stacks. These flags follow the build type's,
  # so their -O level wins: -O1 where the tests spend their run time (the
  # numerics), -O0 on targets with TBEAM_SANITIZE_O0 set (the parsing, report
  # and test code, whose instrumented -O1 compile costs far more than it saves
  # at run time). scripts/sanitize.sh builds and runs it.
  target_compile_options(tbeam_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1
    $<IF:$<BOOL:$<TARGET_PROPERTY:TBEAM_SANITIZE_O0>>,-O0,-O1>)
  target_link_options(tbeam_options INTERFACE -fsanitize=address,undefined)
endif()
