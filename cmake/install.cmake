# tbeam as an installable library: `cmake --install build --prefix P` puts
#   P/bin/tbeam, P/lib/libtbeam_*.a, P/include/tbeam/<module>/*.hpp (the public
#   headers; each module's src/ headers stay private),
#   P/share/tbeam/plots/*.py (verify/plots.hpp finds them beside bin/),
#   P/share/tbeam/cases/*.toml (the bundled cases), and
#   P/lib/cmake/tbeam/ (tbeamConfig.cmake + the exported targets),
# so that another project's CMakeLists.txt can say
#   find_package(tbeam REQUIRED)
#   target_link_libraries(app PRIVATE tbeam::verify)   # or tbeam::tbeam, all of it
# with tbeam::core, ::casefile, ::analytic, ::fem, ::interop, ::compare and
# ::verify as in the build tree (docs/development.md, "tbeam as a library";
# tests/package is the consumer that proves it).
include(CMakePackageConfigHelpers)

set(TBEAM_LIBRARIES tbeam_core tbeam_casefile tbeam_analytic tbeam_fem tbeam_interop
                    tbeam_compare tbeam_verify)
foreach(lib ${TBEAM_LIBRARIES})
  string(REPLACE "tbeam_" "" name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${name})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${name}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

# All of tbeam as one target, tbeam::tbeam.
add_library(tbeam_all INTERFACE)
target_link_libraries(tbeam_all INTERFACE tbeam_verify)
set_target_properties(tbeam_all PROPERTIES EXPORT_NAME tbeam)
add_library(tbeam::tbeam ALIAS tbeam_all)

# tbeam_options (the warning flags) is linked privately by every library; the
# static libraries' link interface names it, so it is exported with them (it
# carries no compile flags to a consumer: a private link is link-only).
set_target_properties(tbeam_options PROPERTIES EXPORT_NAME options)
install(TARGETS ${TBEAM_LIBRARIES} tbeam_all tbeam_options EXPORT tbeamTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tbeam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tbeam/cases
        FILES_MATCHING PATTERN "*.toml")

set(TBEAM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tbeam)
install(EXPORT tbeamTargets NAMESPACE tbeam:: DESTINATION ${TBEAM_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tbeamConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/tbeamConfig.cmake
                              INSTALL_DESTINATION ${TBEAM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tbeamConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tbeamConfig.cmake ${PROJECT_BINARY_DIR}/tbeamConfigVersion.cmake
        DESTINATION ${TBEAM_CMAKE_DIR})
