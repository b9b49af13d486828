# The light stage as a library (so tests can drive it in-process) and the
# thin q3map2 executable.
add_library(q3light STATIC
  command_line.cpp light_options.cpp world_settings.cpp map_paths.cpp fixaas.cpp shader_usage.cpp info.cpp upstream.cpp
  light_inputs.cpp light_trace.cpp light.cpp color_convert.cpp surface_settings.cpp rnm_basis.cpp light_envelopes.cpp form_factor.cpp
  surface_lights.cpp light_ydnar.cpp lightmaps_ydnar.cpp light_grid.cpp light_point_contributions.cpp light_tree.cpp light_reach_index.cpp light_cuts.cpp light_dirt.cpp luxel_lighting.cpp adaptive_samples.cpp
  light_vertex.cpp light_finish.cpp luxel_locator.cpp light_bounce.cpp radiosity_patches.cpp radiosity_transfers.cpp
  radiosity_solver.cpp radiosity_gather.cpp light_falloff.cpp light_phong.cpp light_floodlight.cpp sample_cone.cpp light_filter.cpp
  bsp.cpp bsp_options.cpp bsp_shaders.cpp bsp_brushes.cpp bsp_faces.cpp bsp_texture.cpp bsp_surfaces.cpp
  bsp_tree_build.cpp preview.cpp ssbump.cpp preview_lighting.cpp preview_materials.cpp preview_scene.cpp preview_render.cpp)
target_include_directories(q3light PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(q3light PUBLIC q3bsp q3map q3shaders q3image q3trace q3threads q3hdr q3net PkgConfig::STB)
target_compile_definitions(q3light PUBLIC Q3LIGHT_VERSION="${PROJECT_VERSION}")

add_executable(q3map2 main.cpp)
target_link_libraries(q3map2 PRIVATE q3light)
if(Q3L_WITH_JEMALLOC)
  target_sources(q3map2 PRIVATE allocator_settings.cpp)
  target_link_libraries(q3map2 PRIVATE PkgConfig::JEMALLOC)
endif()
set_target_properties(q3map2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# cmake --install build [--prefix /opt/q3light]: bin/q3map2 and the docs.
include(GNUInstallDirs)
install(TARGETS q3map2 RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
