# Install the library, the public headers (include/ddcodec only) and a package config
# that re-finds the dependencies a static ddcodec needs at link time.
include(CMakePackageConfigHelpers)

install(TARGETS ddcodec ddcodec_decoder EXPORT ddcodecTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/ddcodec"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES "${PROJECT_BINARY_DIR}/include/ddcodec/export.h" "${PROJECT_BINARY_DIR}/include/ddcodec/version.h"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ddcodec)
install(FILES "${PROJECT_SOURCE_DIR}/cmake/FindCHOLMOD.cmake" "${PROJECT_SOURCE_DIR}/cmake/FindXXHASH.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ddcodec)
install(EXPORT ddcodecTargets NAMESPACE ddcodec::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ddcodec)

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/ddcodecConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/ddcodecConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ddcodec)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/ddcodecConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/ddcodecConfig.cmake" "${PROJECT_BINARY_DIR}/ddcodecConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ddcodec)
