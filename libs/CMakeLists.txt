# Reusable pieces, one static library per concept.
add_library(q3common STATIC
  common/log.cpp common/strings.cpp common/tokenizer.cpp common/safe_file.cpp
  common/progress.cpp common/md4.cpp common/memory_limit.cpp)
target_include_directories(q3common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(q3common PUBLIC Threads::Threads)

add_library(q3net STATIC net/radiant_feedback.cpp)
target_include_directories(q3net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(q3net PUBLIC glm::glm)

add_library(q3bsp STATIC
  bsp/bsp_file.cpp bsp/bsp_raven.cpp bsp/bsp_validate.cpp bsp/entities.cpp bsp/srf_file.cpp bsp/map_lights.cpp
  bsp/bsp_info.cpp bsp/patch_mesh.cpp bsp/brush_winding.cpp bsp/winding.cpp bsp/bsp_tree.cpp)
target_link_libraries(q3bsp PUBLIC glm::glm)

add_library(q3map STATIC map/map_file.cpp model/model_file.cpp model/md3_check.cpp model/isolated_import.cpp)
target_link_libraries(q3map PUBLIC q3common glm::glm PRIVATE PkgConfig::ASSIMP)
target_link_libraries(q3bsp PUBLIC q3common)

add_library(q3vfs STATIC vfs/vfs.cpp)
target_link_libraries(q3vfs PUBLIC q3common PkgConfig::MINIZIP ZLIB::ZLIB)

add_library(q3shaders STATIC shaders/shader_parser.cpp shaders/shader_directives.cpp shaders/shader_library.cpp)
target_link_libraries(q3shaders PUBLIC q3vfs)

add_library(q3image STATIC image/image.cpp image/tga_write.cpp image/lightmap_pages.cpp)
target_link_libraries(q3image PUBLIC q3vfs PkgConfig::STB)

add_library(q3threads STATIC threads/thread_pool.cpp)
target_link_libraries(q3threads PUBLIC q3common)

add_library(q3trace STATIC trace/trace_scene.cpp trace/native_bvh.cpp trace/native_scene.cpp trace/embree_scene.cpp)
target_link_libraries(q3trace PUBLIC q3image glm::glm)
if(Q3L_WITH_EMBREE)
  target_link_libraries(q3trace PRIVATE embree)
  target_compile_definitions(q3trace PRIVATE Q3L_HAVE_EMBREE=1)
endif()

add_library(q3hdr STATIC hdr/rgbe.cpp hdr/hdr_files.cpp)
target_include_directories(q3hdr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(q3hdr PUBLIC PkgConfig::OPENEXR)
