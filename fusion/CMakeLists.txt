# fusion: orientation maths and filters. Header-only, freestanding, includes nothing from hal/ or
# drivers/ (checked by the `layering` test); builds the same on host and every target.
add_library(fusion INTERFACE)
target_include_directories(fusion INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(fusion INTERFACE cxx_std_17)
