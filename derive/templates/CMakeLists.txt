# Build files of the generated solvers (written by `snmotion codegen`; the
# template is derive/templates/CMakeLists.txt).  One static library per n,
# snmotion::snm_n3 .. snmotion::snm_n6, usable two ways:
#   add_subdirectory(path/to/generated/c)      then  target_link_libraries(app PRIVATE snmotion::snm_n3)
#   cmake -S generated/c -B build && cmake --install build --prefix P
#       then  find_package(snmotion) (CMAKE_PREFIX_PATH=P)  or  pkg-config snmotion
# C99 without GNU extensions, so the compiler does not fuse a * b + c (the n = 3
# batch entry point is then bitwise the single solve).
cmake_minimum_required(VERSION 3.16)
project(snmotion VERSION @VERSION@ LANGUAGES C)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SNMOTION_NS 3 4 5 6)
foreach(n IN LISTS SNMOTION_NS)
  add_library(snm_n${n} snm_n${n}.c)
  add_library(snmotion::snm_n${n} ALIAS snm_n${n})
  set_target_properties(snm_n${n} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                        POSITION_INDEPENDENT_CODE ON PUBLIC_HEADER snm_n${n}.h EXPORT_NAME snm_n${n})
  target_include_directories(snm_n${n} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(UNIX)
    target_link_libraries(snm_n${n} PUBLIC m)
  endif()
  install(TARGETS snm_n${n} EXPORT snmotionTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

install(EXPORT snmotionTargets NAMESPACE snmotion:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snmotion)
configure_package_config_file(snmotionConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/snmotionConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snmotion)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/snmotionConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/snmotionConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/snmotionConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snmotion)
configure_file(snmotion.pc.in ${CMAKE_CURRENT_BINARY_DIR}/snmotion.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/snmotion.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
