tbeam_add_test(test_interop unit SOURCES test_fe_history.cpp test_calculix_readers.cpp test_calculix_numbers.cpp test_calculix_increment.cpp
               test_calculix_deck.cpp test_calculix_run_info.cpp test_history_arrays.cpp LIBS tbeam_interop)
