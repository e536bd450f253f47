# The installed package (cmake/install.cmake) used by a project outside the
# tree: install_and_consume.sh says what it checks.
add_test(NAME package_install_and_consume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} "$<$<BOOL:${TBEAM_PYTHON_MODULE}>:${TBEAM_PYTHON_MODULE_INTERPRETER}>")
set_tests_properties(package_install_and_consume PROPERTIES LABELS package TIMEOUT 600)

# The build tree's own tbeam finds the plot scripts beside itself, with no
# TBEAM_PLOTS_DIR (the unit tests set it for their own executables).
add_test(NAME package_plots_beside_build_executable
         COMMAND sh -c "d=$(mktemp -d) && env -u TBEAM_PLOTS_DIR $<TARGET_FILE:tbeam> figures --out \"$d\" >/dev/null && ls \"$d\"/*.png >/dev/null; rc=$?; rm -rf \"$d\"; exit $rc")
set_tests_properties(package_plots_beside_build_executable PROPERTIES LABELS package TIMEOUT 120)
