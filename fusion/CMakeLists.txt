# fusion: orientation maths and filters. Header-only, freestanding, includes nothing from hal/ or
# drivers/ (checked by the `layering` test); builds the same on host and every target.
add_library(mpu6050_attitude_fusion INTERFACE)
add_library(mpu6050_attitude::fusion ALIAS mpu6050_attitude_fusion)
set_target_properties(mpu6050_attitude_fusion PROPERTIES EXPORT_NAME fusion)
target_include_directories(mpu6050_attitude_fusion INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/mpu6050_attitude>)
target_compile_features(mpu6050_attitude_fusion INTERFACE cxx_std_17)
