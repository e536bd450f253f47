tbeam_add_test(test_casefile unit SOURCES test_case.cpp LIBS tbeam_casefile)
