# Tools that make the sample maps' assets.
add_executable(make_sample_textures make_sample_textures.cpp)
target_link_libraries(make_sample_textures PRIVATE PkgConfig::STB)
set_target_properties(make_sample_textures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
