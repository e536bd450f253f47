# The installed package (cmake/install.cmake) used by a project outside the
# tree: install_and_consume.sh says what it checks.
add_test(NAME package_install_and_consume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(package_install_and_consume PROPERTIES LABELS package TIMEOUT 600)
