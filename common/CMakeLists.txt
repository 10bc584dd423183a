# cg_common: everything the generator and the engine share that needs no GL.
add_library(cg_common STATIC
  src/mesh.cpp
  src/text.cpp
  src/error.cpp
  src/input_file.cpp
  src/inputs_read.cpp
  src/output_file.cpp
  src/pipe_write.cpp
  src/float_text.cpp
  src/model_write.cpp
  src/model_read.cpp
  src/obj_read.cpp
  src/layout_scan.cpp
  src/layout_fit.cpp
  src/layout_read.cpp
  src/binary_layout.cpp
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
  src/image_header.cpp
  src/stb_decoder.cpp
)
target_include_directories(cg_common PUBLIC include ${CMAKE_BINARY_DIR}/generated)
# stb_image's own code is not ours to warn about. Under the sanitizers its shifts past the width
# its signed overflows on corrupt data (wrong pixels on any real machine, no memory harm) and its
# zero-byte memcpy from a null buffer are
# let through, so that fuzzing reaches the out-of-bounds accesses that matter.
set_source_files_properties(src/stb_decoder.cpp PROPERTIES COMPILE_OPTIONS
  "-w;$<$<BOOL:${CG_SANITIZE}>:-fno-sanitize=shift,signed-integer-overflow,nonnull-attribute>")
# Debian 12's stb_image (2.27) decodes a JPEG scan with whatever Huffman table it names, and one
# the file never defined is the memory of an earlier image: fuzz_image_file found three reads
# outside its tables that way (a symbol index of -2030731; a 17-entry mask indexed with a stray
# size byte, 255; the code-length search running past its 18 limits). The cause is refused before
# decoding (image_header.cpp: a baseline scan uses both tables of every component, whatever its
# spectral range). As defence in depth the decoder is also built from a copy of the packaged header
# with three edits, none of which changes the decoding of a valid table: a table's unused size
# entries are zeroed when it is built, the code-length search stops at its last length, and a code
# whose symbol is not of that code's length is a decode error (the assertion's condition, checked
# first). A header in which any edited line is missing (another stb version) stops the configure,
# naming the line: building it unchecked would silently drop the defence.
find_file(CG_STB_IMAGE_HEADER stb/stb_image.h REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/stb_patch.cmake)
cg_stb_patched_copy("${CG_STB_IMAGE_HEADER}" "${CMAKE_BINARY_DIR}/stb-patched" stb_edits_found)
if(NOT stb_edits_found)
  message(FATAL_ERROR "stb_image: ${CG_STB_IMAGE_HEADER} is not the version (2.27, Debian 12's libstb-dev) "
    "the JPEG Huffman checks were written for: it lacks a line they edit (common/stb_patch.cmake).\n"
    "Revisit the edits for this version (they guard reads outside the decoder's Huffman tables) "
    "rather than building the decoder without them.")
endif()
set_property(SOURCE src/stb_decoder.cpp APPEND PROPERTY INCLUDE_DIRECTORIES "${CMAKE_BINARY_DIR}/stb-patched")
message(STATUS "stb_image: the JPEG Huffman checks added to a copy of ${CG_STB_IMAGE_HEADER}")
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
  src/import/gltf_json_limits.cpp
  src/import/tinygltf_impl.cpp
  src/import/assimp_import.cpp
  src/import/ply_check.cpp
)
target_link_libraries(cg_import PUBLIC cg_common PRIVATE assimp::assimp)
# tinygltf's own code is not the project's: its warnings are not ours to fix.
set_source_files_properties(src/import/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
