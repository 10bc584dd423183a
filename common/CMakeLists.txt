# cg_common: everything the generator and the engine share that needs no GL.
add_library(cg_common STATIC
  src/mesh.cpp
  src/text.cpp
  src/output_file.cpp
  src/float_text.cpp
  src/model_write.cpp
  src/model_read.cpp
  src/obj_read.cpp
  src/patch.cpp
  src/catmull_rom.cpp
  src/image.cpp
  src/text_buffer.cpp
  # glTF 2.0 writing (the generator's .glb/.gltf, the engine's --export)
  src/gltf_document.cpp
  src/gltf_material.cpp
  src/gltf_write.cpp
  src/gltf_mesh_file.cpp
  src/mesh_normals.cpp
)
target_include_directories(cg_common PUBLIC include ${CMAKE_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
target_link_libraries(cg_common PUBLIC cg_glm Threads::Threads PRIVATE stb)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(cg_common PUBLIC nlohmann_json::nlohmann_json)
