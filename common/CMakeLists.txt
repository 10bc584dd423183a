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
  src/bulk_memory.cpp
  src/chunked_text.cpp
  src/png_write.cpp
  # glTF 2.0 writing (the generator's .glb/.gltf, the engine's --export)
  src/gltf_document.cpp
  src/gltf_material.cpp
  src/gltf_write.cpp
  src/gltf_mesh_file.cpp
  src/mesh_normals.cpp
)
target_include_directories(cg_common PUBLIC include ${CMAKE_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)  # Dragonbox: shortest float text (float_text.cpp); header-only: one
                            # shared library fewer to load in every generator run
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET GLOBAL spng)  # PNG writing (png_write.cpp)
target_link_libraries(cg_common PUBLIC cg_glm Threads::Threads PRIVATE stb fmt::fmt-header-only PkgConfig::SPNG)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(cg_common PUBLIC nlohmann_json::nlohmann_json)

# cg_import: model files of other tools (glTF with tinygltf, PLY/STL/OBJ with assimp), for the
# engine's <model file>. Not linked by the generator.
find_package(assimp REQUIRED)
add_library(cg_import STATIC
  src/import/import.cpp
  src/import/import_parts.cpp
  src/import/gltf_import.cpp
  src/import/tinygltf_impl.cpp
  src/import/assimp_import.cpp
  src/import/ply_check.cpp
)
target_link_libraries(cg_import PUBLIC cg_common PRIVATE assimp::assimp stb)
# tinygltf's own code is not the project's: its warnings are not ours to fix.
set_source_files_properties(src/import/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
