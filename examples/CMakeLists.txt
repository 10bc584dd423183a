# The models the example scenes need, made by the generator at build time into
# <build>/examples/ (never committed). Scenes find them there through the working directory:
# scripts/run-demo.sh runs the engine from that folder.
set(models_dir ${CMAKE_BINARY_DIR}/examples)
file(MAKE_DIRECTORY ${models_dir})

set(example_models)
function(example_model output)
  add_custom_command(
    OUTPUT ${models_dir}/${output}
    COMMAND generator ${ARGN} ${output}
    WORKING_DIRECTORY ${models_dir}
    DEPENDS generator
    COMMENT "generator ${ARGN} ${output}"
    VERBATIM)
  set(example_models ${example_models} ${models_dir}/${output} PARENT_SCOPE)
endfunction()

# The solar system (examples/solar.xml)
example_model(sun.3d sphere 1 48 32)
example_model(planet.3d sphere 1 32 24)
example_model(moon.3d sphere 1 16 12)
example_model(asteroid.3d sphere 1 6 4)
example_model(saturn_ring.3d ring 1.3 2.3 96)
example_model(teapot.3d.indexed patch ${CMAKE_CURRENT_SOURCE_DIR}/teapot.patch 8)

# The demo's textures, made procedurally (examples/tools/make_textures.cpp).
add_executable(make_textures tools/make_textures.cpp)
target_link_libraries(make_textures PRIVATE cg_common)
set(textures sun earth mars mercury moon venus jupiter saturn uranus neptune saturn_ring)
list(TRANSFORM textures PREPEND ${models_dir}/)
list(TRANSFORM textures APPEND .png)
add_custom_command(OUTPUT ${textures}
  COMMAND make_textures ${models_dir}
  DEPENDS make_textures
  COMMENT "make_textures: the demo's procedural textures")

# examples/imported.xml: models in other tools' formats, made here (nothing downloaded).
example_model(imported_torus.glb torus 1 0.35 48 24)
example_model(imported_teapot.gltf patch ${CMAKE_CURRENT_SOURCE_DIR}/teapot.patch 8)
set(imported_data ${PROJECT_SOURCE_DIR}/tests/data/import)
add_custom_command(OUTPUT ${models_dir}/tetra.ply ${models_dir}/tetra.stl
  COMMAND ${CMAKE_COMMAND} -E copy ${imported_data}/tetra_binary.ply ${models_dir}/tetra.ply
  COMMAND ${CMAKE_COMMAND} -E copy ${imported_data}/tetra_ascii.stl ${models_dir}/tetra.stl
  DEPENDS ${imported_data}/tetra_binary.ply ${imported_data}/tetra_ascii.stl VERBATIM)
list(APPEND example_models ${models_dir}/tetra.ply ${models_dir}/tetra.stl)
if(TARGET engine)
  add_custom_command(OUTPUT ${models_dir}/ringed_planet.glb
    COMMAND engine ${CMAKE_CURRENT_SOURCE_DIR}/ringed_planet.xml --export ringed_planet.glb
    WORKING_DIRECTORY ${models_dir}
    DEPENDS engine ${CMAKE_CURRENT_SOURCE_DIR}/ringed_planet.xml ${models_dir}/planet.3d
            ${models_dir}/saturn_ring.3d ${models_dir}/moon.3d ${textures}
    COMMENT "engine ringed_planet.xml --export ringed_planet.glb"
    VERBATIM)
  list(APPEND example_models ${models_dir}/ringed_planet.glb)
endif()

add_custom_target(example_models ALL DEPENDS ${example_models} ${textures})
