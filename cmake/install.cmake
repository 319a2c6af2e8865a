# Installation and the CMake package of softpack, included by the top-level CMakeLists.txt.
#
#   cmake --install build --prefix DIR
#
# gives DIR/bin/softpack, DIR/lib/libsoftpack.so, DIR/include/softpack/..., DIR/share/softpack/
# {prm,scripts}/ and DIR/lib/cmake/softpack/ (softpackConfig.cmake and friends), so that another
# project needs only find_package(softpack) and target_link_libraries(app softpack::softpack)
# (doc/framework.md). The folders are GNUInstallDirs' (lib/ is lib/<multiarch> for a /usr prefix).
include(CMakePackageConfigHelpers)

set(SOFTPACK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/softpack)
set(SOFTPACK_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/softpack)

# The installed library finds the installed scripts relative to its own folder
# (source/base/install_paths.cc), so an install moved as a whole, or made with --prefix, still does.
file(RELATIVE_PATH _softpack_scripts_from_libdir ${CMAKE_INSTALL_FULL_LIBDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/softpack/scripts)
set_source_files_properties(${CMAKE_SOURCE_DIR}/source/base/install_paths.cc PROPERTIES
  COMPILE_DEFINITIONS SOFTPACK_INSTALLED_SCRIPTS_FROM_LIBDIR="${_softpack_scripts_from_libdir}")

# RPATH: the installed executable finds the installed library through $ORIGIN; both keep the
# folders of libraries outside the build tree (deal.II and its dependencies, when not in /usr).
file(RELATIVE_PATH _softpack_lib_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(softpack PROPERTIES
  INSTALL_RPATH "$ORIGIN/${_softpack_lib_from_bindir}" INSTALL_RPATH_USE_LINK_PATH TRUE
  EXPORT_NAME executable)
set_target_properties(softpack_lib PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE EXPORT_NAME softpack)
# Nothing compiles against the executable: export none of the flags deal_ii_setup_target gave it.
set_target_properties(softpack PROPERTIES INTERFACE_COMPILE_OPTIONS "" INTERFACE_COMPILE_DEFINITIONS "")

install(TARGETS softpack_lib EXPORT softpackTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS softpack EXPORT softpackTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/softpack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/prm/ DESTINATION ${SOFTPACK_INSTALL_DATADIR}/prm
        FILES_MATCHING PATTERN "*.prm")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scripts/ DESTINATION ${SOFTPACK_INSTALL_DATADIR}/scripts
        USE_SOURCE_PERMISSIONS FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

# The package: softpack::softpack (the library), softpack::executable, softpack_setup_target().
install(EXPORT softpackTargets NAMESPACE softpack:: DESTINATION ${SOFTPACK_INSTALL_CMAKEDIR})

if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(SOFTPACK_DEAL_II_FLAVOUR DEBUG)
else()
  set(SOFTPACK_DEAL_II_FLAVOUR RELEASE)
endif()
set(SOFTPACK_BUILD_DEAL_II_DIR "${deal.II_DIR}")
set(SOFTPACK_INSTALL_BINDIR ${CMAKE_INSTALL_BINDIR})
set(SOFTPACK_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/softpackConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/softpackConfig.cmake
  INSTALL_DESTINATION ${SOFTPACK_INSTALL_CMAKEDIR}
  PATH_VARS SOFTPACK_INSTALL_BINDIR SOFTPACK_INSTALL_INCLUDEDIR SOFTPACK_INSTALL_DATADIR)
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/softpackConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/softpackConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/softpackConfigVersion.cmake
        DESTINATION ${SOFTPACK_INSTALL_CMAKEDIR})
