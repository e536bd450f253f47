# tbeam_interop: other codes' files — the tbeam FE-history CSV, CalculiX's
# deck (written), its .frd/.dat results and run information (read). The
# numerics that judge what is read live in compare/.
add_library(tbeam_interop src/text_input.cpp src/fe_history.cpp src/calculix_text.cpp
                          src/calculix_run_info.cpp src/calculix_frd.cpp src/calculix_deck_reader.cpp
                          src/calculix_dat.cpp src/calculix_results.cpp src/calculix_deck.cpp
                          src/history_arrays.cpp)
add_library(tbeam::interop ALIAS tbeam_interop)
target_include_directories(tbeam_interop PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbeam_interop PUBLIC tbeam_core tbeam_fem
                                    PRIVATE fmt::fmt nlohmann_json::nlohmann_json tbeam_options)
