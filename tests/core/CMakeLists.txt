tbeam_add_test(test_core unit SOURCES test_output.cpp test_range.cpp test_model.cpp test_physical_input.cpp test_train.cpp LIBS tbeam_core)
