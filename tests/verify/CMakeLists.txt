tbeam_add_test(test_verify unit SOURCES test_study.cpp LIBS tbeam_verify)
