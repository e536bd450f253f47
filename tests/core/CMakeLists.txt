tbeam_add_test(test_core unit SOURCES test_output.cpp test_range.cpp test_model.cpp LIBS tbeam_core)
