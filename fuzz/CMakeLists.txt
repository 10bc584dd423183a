# libFuzzer targets for the readers of user files. Built only with clang and -DCG_FUZZ=ON
# (scripts/fuzz.sh configures build-fuzz/ that way, with -DCG_SANITIZE=ON for ASan + UBSan):
#   in memory:   fuzz_patch  cg::parse_patch, then tessellate     fuzz_model  cg::parse_model
#                fuzz_scene  cg::scene::parse_scene without reading assets
#                fuzz_import cg::import::parse_model (glTF, PLY, STL, OBJ through tinygltf and assimp)
#   through files (the block reader, image decoding, the writers and OutputFile):
#                fuzz_model_file  read_model_file at any block size, then every writer and back
#                fuzz_image_file  read_image, then write_png and back
#                fuzz_scene_file  load_scene reading every model and texture it names
#                fuzz_obj_mtl     an OBJ and its .mtl through cg::import::read_model, then its textures
# Each target's seed corpus is copied to <build>/fuzz/corpus/<target>/ at build time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "CG_FUZZ needs clang (libFuzzer); configure with CXX=clang++ CC=clang. Skipping fuzz/.")
  return()
endif()
if(NOT CG_SANITIZE)
  message(STATUS "CG_FUZZ without CG_SANITIZE: the fuzz targets find crashes but not memory errors")
endif()

# Coverage for libFuzzer in the code under test, not only in the targets.
foreach(lib cg_common cg_engine_core cg_import)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

set(CG_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_BINARY_DIR}/corpus)
# Scenes are parsed with read_assets=false, but the files they name must still exist: every
# model and texture name the scene seeds use gets an empty stand-in in this folder, so the
# loader gets past <model> into the rest of the file.
set(CG_FUZZ_ASSET_DIR ${CMAKE_CURRENT_BINARY_DIR}/assets)

function(cg_fuzz_target name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE CG_FUZZ_ASSET_DIR="${CG_FUZZ_ASSET_DIR}"
    CG_FUZZ_FILE_ASSET_DIR="${CG_FUZZ_FILE_ASSET_DIR}")
endfunction()
# fuzz_scene_file reads its assets: here every name the seeds use holds a real small model or image.
set(CG_FUZZ_FILE_ASSET_DIR ${CMAKE_CURRENT_BINARY_DIR}/file-assets)

cg_fuzz_target(fuzz_patch fuzz_patch.cpp cg_common)
cg_fuzz_target(fuzz_model fuzz_model.cpp cg_common)
cg_fuzz_target(fuzz_scene fuzz_scene.cpp cg_engine_core)
cg_fuzz_target(fuzz_import fuzz_import.cpp cg_import)
cg_fuzz_target(fuzz_model_file fuzz_model_file.cpp cg_common)
cg_fuzz_target(fuzz_image_file fuzz_image_file.cpp cg_common)
cg_fuzz_target(fuzz_scene_file fuzz_scene_file.cpp cg_engine_core)
cg_fuzz_target(fuzz_obj_mtl fuzz_obj_mtl.cpp cg_import)
target_compile_definitions(fuzz_obj_mtl PRIVATE CG_FUZZ_TINY_PNG="${PROJECT_SOURCE_DIR}/tests/bad_inputs/shared/tiny.png")

# ---- seed corpora ----------------------------------------------------------------------------
set(src ${PROJECT_SOURCE_DIR})
file(GLOB_RECURSE patch_seeds CONFIGURE_DEPENDS
  ${src}/examples/*.patch ${src}/tests/data/*.patch ${src}/tests/bad_inputs/*.patch ${src}/fuzz/seeds/patch/*)
file(GLOB_RECURSE model_seeds CONFIGURE_DEPENDS
  ${src}/tests/data/*.3d ${src}/tests/data/*.indexed ${src}/tests/data/*.obj
  ${src}/tests/bad_inputs/*.3d ${src}/tests/bad_inputs/*.indexed ${src}/fuzz/seeds/model/*)
file(GLOB_RECURSE import_seeds CONFIGURE_DEPENDS
  ${src}/tests/data/import/*.glb ${src}/tests/data/import/*.gltf ${src}/tests/data/import/*.ply
  ${src}/tests/data/import/*.stl ${src}/tests/data/import/*.obj ${src}/fuzz/seeds/import/*
  ${src}/tests/bad_inputs/*.glb ${src}/tests/bad_inputs/*.gltf)
file(GLOB_RECURSE scene_seeds CONFIGURE_DEPENDS
  ${src}/examples/*.xml ${src}/tests/data/*.xml ${src}/tests/bad_inputs/*.xml ${src}/fuzz/seeds/scene/*)

# Seeds are copied under names made from their paths (many are called scene.xml).
function(cg_fuzz_seeds target)
  set(outputs)
  foreach(seed ${ARGN})
    file(RELATIVE_PATH rel ${src} ${seed})
    string(REGEX REPLACE "[^A-Za-z0-9_.-]" "_" flat ${rel})
    set(out ${CG_FUZZ_CORPUS_DIR}/${target}/${flat})
    add_custom_command(OUTPUT ${out} COMMAND ${CMAKE_COMMAND} -E copy ${seed} ${out} DEPENDS ${seed} VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  add_custom_target(${target}_seeds DEPENDS ${outputs})
  add_dependencies(${target} ${target}_seeds)
endfunction()
file(GLOB_RECURSE image_seeds CONFIGURE_DEPENDS
  ${src}/tests/data/*.png ${src}/tests/bad_inputs/*.png ${src}/tests/bad_inputs/*.jpg ${src}/tests/bad_inputs/*.bmp
  ${src}/tests/bad_inputs/*.tga ${src}/tests/bad_inputs/*.gif ${src}/tests/bad_inputs/*.psd ${src}/tests/bad_inputs/*.ppm
  ${src}/tests/bad_inputs/*.hdr ${src}/fuzz/seeds/image/*)
cg_fuzz_seeds(fuzz_patch ${patch_seeds})
cg_fuzz_seeds(fuzz_model ${model_seeds})
cg_fuzz_seeds(fuzz_scene ${scene_seeds})
cg_fuzz_seeds(fuzz_import ${import_seeds})
cg_fuzz_seeds(fuzz_model_file ${model_seeds})
cg_fuzz_seeds(fuzz_image_file ${image_seeds})
cg_fuzz_seeds(fuzz_scene_file ${scene_seeds})
file(GLOB obj_mtl_seeds CONFIGURE_DEPENDS ${src}/fuzz/seeds/obj_mtl/*)
cg_fuzz_seeds(fuzz_obj_mtl ${obj_mtl_seeds})

# Stand-ins for the asset names in the scene seeds (file="..." and texture="...").
set(asset_names)
foreach(seed ${scene_seeds})
  file(STRINGS ${seed} lines REGEX "(file|texture)[ \t]*=")
  foreach(line ${lines})
    string(REGEX MATCHALL "(file|texture)[ \t]*=[ \t]*[\"'][^\"'<>]+[\"']" found "${line}")
    foreach(item ${found})
      string(REGEX REPLACE ".*[\"']([^\"']+)[\"']$" "\\1" name "${item}")
      if(NOT name MATCHES "^/" AND NOT name MATCHES "\\.\\.")
        list(APPEND asset_names ${name})
      endif()
    endforeach()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES asset_names)
foreach(name ${asset_names})
  if(NOT EXISTS ${CG_FUZZ_ASSET_DIR}/${name})
    file(WRITE ${CG_FUZZ_ASSET_DIR}/${name} "")
  endif()
endforeach()

# Real stand-ins for fuzz_scene_file: a triangle under every model name, a 2x2 PNG under every
# other (the readers tell forms by content, so a .jpg name holding PNG bytes is read as PNG).
file(READ ${src}/tests/bad_inputs/shared/tri.3d stand_in_model)
foreach(name ${asset_names})
  if(NOT EXISTS ${CG_FUZZ_FILE_ASSET_DIR}/${name})
    if(name MATCHES "\\.(3d|indexed|obj)$")
      file(WRITE ${CG_FUZZ_FILE_ASSET_DIR}/${name} "${stand_in_model}")
    else()
      configure_file(${src}/tests/bad_inputs/shared/tiny.png ${CG_FUZZ_FILE_ASSET_DIR}/${name} COPYONLY)
    endif()
  endif()
endforeach()
