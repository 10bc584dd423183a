# cg_common: everything the generator and the engine share that needs no GL.
add_library(cg_common STATIC
  src/mesh.cpp
  src/text.cpp
  src/error.cpp
  src/input_file.cpp
  src/output_file.cpp
  src/float_text.cpp
  src/model_write.cpp
  src/model_read.cpp
  src/obj_read.cpp
  src/patch.cpp
  src/catmull_rom.cpp
  src/image.cpp
  src/image_header.cpp
  src/stb_decoder.cpp
  src/text_buffer.cpp
)
target_include_directories(cg_common PUBLIC include ${CMAKE_BINARY_DIR}/generated)
# stb_image's own code is not ours to warn about. Under the sanitizers its shifts past the width
# its signed overflows on corrupt data (wrong pixels on any real machine, no memory harm) and its
# zero-byte memcpy from a null buffer are
# let through, so that fuzzing reaches the out-of-bounds accesses that matter.
set_source_files_properties(src/stb_decoder.cpp PROPERTIES COMPILE_OPTIONS
  "-w;$<$<BOOL:${CG_SANITIZE}>:-fno-sanitize=shift,signed-integer-overflow,nonnull-attribute>")
find_package(Threads REQUIRED)
target_link_libraries(cg_common PUBLIC cg_glm Threads::Threads PRIVATE stb)
