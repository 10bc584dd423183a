# The web page's scene module: the engine's GL-free rooms (the scene loader, animation, the model
# and patch readers, the glTF writer) compiled to WebAssembly with emscripten, with one entry
# point (scene_module.cpp). No GL, GLUT or assimp: OBJ is read by the project's own OBJ reader
# without its materials, PLY and STL get a message instead (no_assimp.cpp).
#
# Configured by scripts/build-wasm.sh (emcmake cmake -S web/wasm ...), never by the project's own
# CMakeLists.txt: it needs emscripten's toolchain. Inputs:
#   CG_TINYXML2_SOURCE   the folder of tinyxml2's source (Debian's source package, fetched by
#                        scripts/fetch-web-sources.sh into the build folder)
#   CG_SYSTEM_INCLUDE    where the header-only libraries are (default /usr/include): GLM, stb,
#                        fmt, nlohmann-json and tinygltf are reached through a folder of links to
#                        them, never through -I/usr/include (emscripten has its own C library).
# Output: scene_reader.js (an ES module factory) and scene_reader.wasm.
cmake_minimum_required(VERSION 3.18)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/../../CMakeLists.txt cg_root_cmake)
string(REGEX MATCH "project\\(cgtoolchain VERSION ([0-9.]+)" cg_version_match "${cg_root_cmake}")
project(cg_scene_module VERSION ${CMAKE_MATCH_1} LANGUAGES C CXX)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/wasm is built with emscripten's toolchain (scripts/build-wasm.sh)")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(CG_TINYXML2_SOURCE "" CACHE PATH "tinyxml2's source folder (tinyxml2.cpp, tinyxml2.h)")
set(CG_SYSTEM_INCLUDE /usr/include CACHE PATH "where GLM, stb, fmt, nlohmann-json and tinygltf are")
if(NOT EXISTS "${CG_TINYXML2_SOURCE}/tinyxml2.cpp")
  message(FATAL_ERROR "no tinyxml2.cpp in CG_TINYXML2_SOURCE (${CG_TINYXML2_SOURCE}): "
    "scripts/fetch-web-sources.sh fetches it")
endif()

set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(links ${CMAKE_BINARY_DIR}/system-links)
file(MAKE_DIRECTORY ${links})
foreach(name glm stb fmt nlohmann tiny_gltf.h)
  if(NOT EXISTS "${CG_SYSTEM_INCLUDE}/${name}")
    message(FATAL_ERROR "${CG_SYSTEM_INCLUDE}/${name} is missing (scripts/install-deps.sh installs it)")
  endif()
  file(CREATE_LINK "${CG_SYSTEM_INCLUDE}/${name}" "${links}/${name}" SYMBOLIC)
endforeach()
configure_file(${root}/common/version.hpp.in ${CMAKE_BINARY_DIR}/generated/cg/version.hpp @ONLY)
include(${root}/common/stb_patch.cmake)
cg_stb_patched_copy("${CG_SYSTEM_INCLUDE}/stb/stb_image.h" "${CMAKE_BINARY_DIR}/stb-patched" stb_edits_found)
if(stb_edits_found)
  set_property(SOURCE ${root}/common/src/stb_decoder.cpp APPEND PROPERTY INCLUDE_DIRECTORIES
    "${CMAKE_BINARY_DIR}/stb-patched")
endif()

add_executable(scene_reader
  scene_module.cpp
  no_assimp.cpp
  png_write_stb.cpp
  ${CG_TINYXML2_SOURCE}/tinyxml2.cpp
  # common/: meshes, model and patch files, images, glTF writing
  ${root}/common/src/mesh.cpp
  ${root}/common/src/text.cpp
  ${root}/common/src/error.cpp
  ${root}/common/src/input_file.cpp
  ${root}/common/src/inputs_read.cpp
  ${root}/common/src/pipe_write.cpp
  ${root}/common/src/output_file.cpp
  ${root}/common/src/float_text.cpp
  ${root}/common/src/model_write.cpp
  ${root}/common/src/model_read.cpp
  ${root}/common/src/obj_read.cpp
  ${root}/common/src/layout_scan.cpp
  ${root}/common/src/layout_fit.cpp
  ${root}/common/src/layout_read.cpp
  ${root}/common/src/binary_layout.cpp
  ${root}/common/src/patch.cpp
  ${root}/common/src/catmull_rom.cpp
  ${root}/common/src/image.cpp
  ${root}/common/src/bulk_memory.cpp
  ${root}/common/src/chunked_text.cpp
  ${root}/common/src/gltf_document.cpp
  ${root}/common/src/gltf_material.cpp
  ${root}/common/src/gltf_write.cpp
  ${root}/common/src/gltf_mesh_file.cpp
  ${root}/common/src/mesh_normals.cpp
  ${root}/common/src/image_header.cpp
  ${root}/common/src/stb_decoder.cpp
  # common/src/import: glTF models through tinygltf (PLY, STL, OBJ: no_assimp.cpp)
  ${root}/common/src/import/import.cpp
  ${root}/common/src/import/import_parts.cpp
  ${root}/common/src/import/gltf_import.cpp
  ${root}/common/src/import/gltf_json_limits.cpp
  ${root}/common/src/import/tinygltf_impl.cpp
  # engine/: scene files, animation, the glTF export
  ${root}/engine/scene/loader.cpp
  ${root}/engine/scene/xml_repair.cpp
  ${root}/engine/scene/xml_document.cpp
  ${root}/engine/scene/xml_limits.cpp
  ${root}/engine/scene/load_context.cpp
  ${root}/engine/scene/attributes.cpp
  ${root}/engine/scene/leading_number.cpp
  ${root}/engine/scene/colour_range.cpp
  ${root}/engine/scene/xml_balance.cpp
  ${root}/engine/scene/asset_resolver.cpp
  ${root}/engine/scene/view.cpp
  ${root}/engine/scene/lights.cpp
  ${root}/engine/scene/transforms.cpp
  ${root}/engine/scene/models.cpp
  ${root}/engine/anim/evaluate.cpp
  ${root}/engine/anim/path_frames.cpp
  ${root}/engine/anim/extent.cpp
  ${root}/engine/export/cycle.cpp
  ${root}/engine/export/channels.cpp
  ${root}/engine/export/node_tree.cpp
  ${root}/engine/export/assets_export.cpp
  ${root}/engine/export/scene_export.cpp
)
# The libraries' own code is not ours to warn about.
set_source_files_properties(${CG_TINYXML2_SOURCE}/tinyxml2.cpp ${root}/common/src/stb_decoder.cpp
  ${root}/common/src/import/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(scene_reader PRIVATE ${root}/common/include ${root}/engine
  ${CMAKE_BINARY_DIR}/generated)
# The libraries' headers are not ours to warn about either (GLM's volatile use under C++20).
target_include_directories(scene_reader SYSTEM PRIVATE ${CG_TINYXML2_SOURCE} ${links})
target_compile_definitions(scene_reader PRIVATE GLM_FORCE_SILENT_WARNINGS GLM_ENABLE_EXPERIMENTAL FMT_HEADER_ONLY)
# C++ exceptions carry the engine's messages (UserError): emscripten turns catching off unless asked.
target_compile_options(scene_reader PRIVATE -Wall -Wextra -fexceptions)
# libc++ 14 has no std::from_chars for floating point: float_from_chars.hpp supplies it.
target_compile_options(scene_reader PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/float_from_chars.hpp)
target_link_options(scene_reader PRIVATE -fexceptions
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createSceneReader -sENVIRONMENT=web
  -sALLOW_MEMORY_GROWTH=1 -sFORCE_FILESYSTEM=1
  "-sEXPORTED_FUNCTIONS=['_cg_read_scene']"
  "-sEXPORTED_RUNTIME_METHODS=['FS','ccall']")
set_target_properties(scene_reader PROPERTIES SUFFIX ".js")
