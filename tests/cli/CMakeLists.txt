tbeam_add_test(test_cli unit SOURCES test_cli.cpp LIBS tbeam_core)
add_dependencies(test_cli tbeam)
