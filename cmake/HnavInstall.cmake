# `cmake --install`: headers, static libraries and the CMake package hnav (find_package(hnav CONFIG COMPONENTS ...)).
# One export set per module, so a consumer loads (and finds the dependencies of) only the modules it asks for.
include(CMakePackageConfigHelpers)
set(HNAV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hnav CACHE STRING "Where the hnav CMake package goes")

get_property(HNAV_BUILT_MODULES GLOBAL PROPERTY HNAV_MODULES)
set(HNAV_PACKAGE_MODULE_DEPS "")
foreach(module IN LISTS HNAV_BUILT_MODULES)
  get_property(excluded GLOBAL PROPERTY HNAV_EXCLUDED_HEADERS_${module})
  set(exclude_args "")
  foreach(header IN LISTS excluded)
    list(APPEND exclude_args PATTERN ${header} EXCLUDE)
  endforeach()
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hnav/${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hnav
          FILES_MATCHING PATTERN "*.hpp" ${exclude_args})
  install(TARGETS hnav_${module} EXPORT hnav-${module}-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT hnav-${module}-targets NAMESPACE hnav:: DESTINATION ${HNAV_INSTALL_CMAKEDIR})
  get_property(deps GLOBAL PROPERTY HNAV_MODULE_DEPS_${module})
  string(APPEND HNAV_PACKAGE_MODULE_DEPS "set(_hnav_module_deps_${module} \"${deps}\")\n")
endforeach()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hnav-config.cmake.in
                              ${PROJECT_BINARY_DIR}/hnav-config.cmake
                              INSTALL_DESTINATION ${HNAV_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hnav-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hnav-config.cmake ${PROJECT_BINARY_DIR}/hnav-config-version.cmake
        DESTINATION ${HNAV_INSTALL_CMAKEDIR})
install(TARGETS hnav ${HNAV_SYSTEM_EXECUTABLES} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
