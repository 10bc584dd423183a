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
  src/bulk_memory.cpp
  src/chunked_text.cpp
  src/png_write.cpp
)
target_include_directories(cg_common PUBLIC include ${CMAKE_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)  # Dragonbox: shortest float text (float_text.cpp); header-only: one
                            # shared library fewer to load in every generator run
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET GLOBAL spng)  # PNG writing (png_write.cpp)
target_link_libraries(cg_common PUBLIC cg_glm Threads::Threads PRIVATE stb fmt::fmt-header-only PkgConfig::SPNG)
