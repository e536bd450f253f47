tbeam_add_test(test_cli unit SOURCES test_cli.cpp LIBS tbeam_core)
add_dependencies(test_cli tbeam)
tbeam_add_test(test_gate_integrity unit SOURCES test_gate_integrity.cpp LIBS tbeam_core)
add_dependencies(test_gate_integrity tbeam)
