# The q3map2 stages, one library per stage folder. A library's include
# directory is its own folder, and it sees only the headers of the libraries
# it links, so the links below are the allowed dependencies: a header used
# from a folder that may not depend on it does not compile.
#
#   settings   the options and keys every stage reads, declared once
#   inputs     BSP, .srf, entities, shaders and images through the VFS
#   sampling   direction sets, tangent frames, form factors, the RNM basis
#   sources    light sources from entities and shaders, their envelopes
#   model      one light at one receiver, what reaches a box, shadow rays,
#              the light tree and its cuts
#   surfaces   surface settings, raw lightmaps and luxel placement, the
#              float stores, supersampling and filters, vertex samples
#   grid       the light grid and its ambient cubes
#   radiosity  patches, transfers, the solution, gathering
#   output     finishing terms, encoders, the files a run writes
#   incremental  the cache of an incremental relight and its keys
#   (this folder) the light stage itself in q3map2's file roles
#   bsp, preview, utilities: the other stages
#   commands   the q3map2 command over all of them
function(q3_stage_library name dir)
  cmake_parse_arguments(L "" "" "SOURCES;LINKS" ${ARGN})
  list(TRANSFORM L_SOURCES PREPEND ${dir}/)
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  target_link_libraries(${name} PUBLIC ${L_LINKS})
endfunction()

q3_stage_library(q3l_settings settings
  SOURCES map_keys.cpp game_profiles.cpp light_options.cpp world_settings.cpp command_line.cpp bsp_options.cpp
  LINKS q3bsp q3shaders q3trace)
q3_stage_library(q3l_inputs inputs
  SOURCES map_paths.cpp light_inputs.cpp shader_usage.cpp bump_sources.cpp model_entities.cpp model_placement.cpp custom_shader_origins.cpp archived_bsp.cpp
  LINKS q3l_settings q3bsp q3shaders q3image q3vfs)
q3_stage_library(q3l_sampling sampling
  SOURCES directions.cpp tangent_frames.cpp form_factor.cpp rnm_basis.cpp
  LINKS q3common glm::glm)
q3_stage_library(q3l_sources sources
  SOURCES entity_lights.cpp surface_lights.cpp sun_lights.cpp sky_probes.cpp light_falloff.cpp light_envelopes.cpp styled_lights.cpp
  LINKS q3l_inputs q3l_sampling q3bsp)
q3_stage_library(q3l_model model
  SOURCES light_visibility.cpp illuminator.cpp point_contributions.cpp light_cuts.cpp light_tree.cpp light_reach_index.cpp
  LINKS q3l_sources q3l_sampling q3trace)
q3_stage_library(q3l_surfaces surfaces
  SOURCES surface_settings.cpp shadow_casting.cpp light_phong.cpp raw_lightmap.cpp luxel_mapping.cpp
          adaptive_samples.cpp light_filter.cpp vertex_samples.cpp luxel_memory.cpp
  LINKS q3l_model q3l_inputs)
q3_stage_library(q3l_grid grid
  SOURCES light_grid.cpp cube_fit.cpp
  LINKS q3l_model q3threads)
q3_stage_library(q3l_radiosity radiosity
  SOURCES radiosity_patches.cpp radiosity_transfers.cpp radiosity_solver.cpp radiosity_gather.cpp bounce_lights.cpp
  LINKS q3l_surfaces q3l_sampling q3threads)
q3_stage_library(q3l_output output
  SOURCES light_finish.cpp light_dirt.cpp light_floodlight.cpp sample_cone.cpp color_convert.cpp raven_styles.cpp page_fill.cpp debug_colours.cpp vertex_approx.cpp custom_shaders.cpp light_styles.cpp
          vertex_colors.cpp grid_encode.cpp light_files.cpp
  LINKS q3l_surfaces q3l_grid q3hdr q3image)

q3_stage_library(q3l_incremental incremental
  SOURCES light_cache.cpp work_keys.cpp incremental_run.cpp grid_blocks.cpp luxel_pieces.cpp
  LINKS q3l_sources q3l_inputs q3l_grid q3l_surfaces q3l_output)

# The light stage: q3map2's file roles (light.cpp the pass order,
# light_ydnar.cpp illumination of luxels and vertexes, lightmaps_ydnar.cpp
# layout and storage, light_bounce.cpp bounced light, light_trace.cpp the
# trace scene) and its command.
add_library(q3light STATIC
  light.cpp light_main.cpp light_ydnar.cpp lightmaps_ydnar.cpp light_bounce.cpp light_trace.cpp)
target_include_directories(q3light PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(q3light PUBLIC q3l_output q3l_radiosity q3l_grid q3l_surfaces q3l_incremental q3l_utilities q3threads q3net)

q3_stage_library(q3l_bspstage bsp
  SOURCES bsp.cpp bsp_shaders.cpp bsp_brushes.cpp bsp_origin_brushes.cpp bsp_faces.cpp bsp_texture.cpp bsp_surfaces.cpp bsp_tree_build.cpp
  LINKS q3l_inputs q3map q3shaders q3image)
q3_stage_library(q3l_preview preview
  SOURCES preview.cpp preview_options.cpp preview_lighting.cpp preview_materials.cpp preview_scene.cpp preview_render.cpp
  LINKS q3l_inputs q3l_sampling q3trace q3image q3hdr q3threads PkgConfig::STB)
q3_stage_library(q3l_utilities utilities
  SOURCES info.cpp fixaas.cpp ssbump.cpp upstream.cpp lightmap_export.cpp
  LINKS q3l_inputs q3l_sampling q3threads q3image)

# The command: the stage switch, -help and the settings docs, the editor's
# compile monitor; main.cpp only hands it the arguments.
q3_stage_library(q3l_commands commands
  SOURCES q3map2_main.cpp editor_monitor.cpp options_doc.cpp
  LINKS q3light q3l_bspstage q3l_preview q3l_utilities q3net)
target_compile_definitions(q3l_commands PRIVATE Q3LIGHT_VERSION="${PROJECT_VERSION}")

add_executable(q3map2 main.cpp)
target_link_libraries(q3map2 PRIVATE q3l_commands)
if(Q3L_WITH_JEMALLOC)
  target_sources(q3map2 PRIVATE allocator_settings.cpp)
  target_link_libraries(q3map2 PRIVATE PkgConfig::JEMALLOC)
endif()
set_target_properties(q3map2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# cmake --install build [--prefix /opt/q3light]: bin/q3map2 and the docs.
include(GNUInstallDirs)
install(TARGETS q3map2 RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
