# Install rules and the package files: the freestanding headers of fusion/, drivers/mpu6050/, the
# hal/ interfaces and firmware/protocol/ under include/mpu6050_attitude/, the default assert
# handler's library, a CMake package config (find_package(mpu6050_attitude CONFIG) gives
# mpu6050_attitude::fusion, ::hal, ::driver, ::protocol) and a pkg-config file. `cpack` makes a
# tarball of the same files.
include_guard(GLOBAL)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND NOT DEFINED CMAKE_INSTALL_LIBDIR)
    set(CMAKE_INSTALL_LIBDIR lib) # bare metal: no multiarch folder to guess
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(mpu6050_attitude_include_dir ${CMAKE_INSTALL_INCLUDEDIR}/mpu6050_attitude)
set(mpu6050_attitude_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mpu6050_attitude)

# Headers, keeping the paths the sources include them by ("fusion/quaternion.hpp").
install(DIRECTORY ${PROJECT_SOURCE_DIR}/fusion DESTINATION ${mpu6050_attitude_include_dir}
        COMPONENT development FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/drivers/mpu6050
        DESTINATION ${mpu6050_attitude_include_dir}/drivers COMPONENT development
        FILES_MATCHING PATTERN "*.hpp" PATTERN "sim" EXCLUDE) # the model is a host tool
install(DIRECTORY ${PROJECT_SOURCE_DIR}/firmware/protocol
        DESTINATION ${mpu6050_attitude_include_dir}/firmware COMPONENT development
        FILES_MATCHING PATTERN "*.hpp")
file(GLOB mpu6050_attitude_hal_interfaces ${PROJECT_SOURCE_DIR}/hal/*.hpp)
install(FILES ${mpu6050_attitude_hal_interfaces} DESTINATION ${mpu6050_attitude_include_dir}/hal
        COMPONENT development)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
        COMPONENT development)

install(TARGETS mpu6050_attitude_fusion mpu6050_attitude_hal mpu6050_attitude_hal_assert
                mpu6050_attitude_driver mpu6050_attitude_protocol
        EXPORT mpu6050_attitude_targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(EXPORT mpu6050_attitude_targets NAMESPACE mpu6050_attitude::
        FILE mpu6050_attitude-targets.cmake DESTINATION ${mpu6050_attitude_cmake_dir}
        COMPONENT development)

configure_package_config_file(${PROJECT_SOURCE_DIR}/toolchain/package/config.cmake.in
    ${PROJECT_BINARY_DIR}/package/mpu6050_attitude-config.cmake
    INSTALL_DESTINATION ${mpu6050_attitude_cmake_dir})
# Same major version = compatible: the interfaces change only with the major version.
write_basic_package_version_file(
    ${PROJECT_BINARY_DIR}/package/mpu6050_attitude-config-version.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/mpu6050_attitude-config.cmake
              ${PROJECT_BINARY_DIR}/package/mpu6050_attitude-config-version.cmake
        DESTINATION ${mpu6050_attitude_cmake_dir} COMPONENT development)

# pkg-config: one module for the whole library (the headers and the default assert handler),
# relocatable: the prefix is found from the .pc file's own folder, so `cmake --install --prefix`
# at install time gives a correct file.
file(RELATIVE_PATH mpu6050_attitude_pc_to_prefix
     /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" mpu6050_attitude_pc_to_prefix ${mpu6050_attitude_pc_to_prefix})
configure_file(${PROJECT_SOURCE_DIR}/toolchain/package/mpu6050_attitude.pc.in
               ${PROJECT_BINARY_DIR}/package/mpu6050_attitude.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/mpu6050_attitude.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT development)

set(CPACK_PACKAGE_NAME mpu6050_attitude)
set(CPACK_PACKAGE_VENDOR "mpu6050_attitude")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}: headers and CMake package")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR TGZ)
set(CPACK_SOURCE_GENERATOR "")
set(CPACK_COMPONENTS_ALL development)
set(CPACK_PACKAGE_FILE_NAME
    "mpu6050_attitude-${PROJECT_VERSION}-${CMAKE_SYSTEM_NAME}-${CMAKE_SYSTEM_PROCESSOR}")
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)
