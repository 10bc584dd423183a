# The viewer's panel: Dear ImGui from Debian's libimgui-dev (its static library and headers),
# with the GLUT platform and OpenGL2 renderer backends compiled from the package's sources.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
include(${CMAKE_CURRENT_SOURCE_DIR}/ImGuiBackends.cmake)

set(CG_IMGUI_BACKENDS_DIR "/usr/share/doc/libimgui-dev/examples/backends" CACHE PATH
    "Folder with Dear ImGui's backend sources (libimgui-dev's examples/backends)")
cg_imgui_backend_source(glut_backend imgui_impl_glut.cpp "${CG_IMGUI_BACKENDS_DIR}"
                        "${CMAKE_CURRENT_BINARY_DIR}/imgui_backends")
cg_imgui_backend_source(opengl2_backend imgui_impl_opengl2.cpp "${CG_IMGUI_BACKENDS_DIR}"
                        "${CMAKE_CURRENT_BINARY_DIR}/imgui_backends")

# Debian's libimgui.a also carries prebuilt copies of these two backends; the objects compiled
# here come first on the link line, so the linker takes these and never pulls the archive's.
# They link no GL library: the engine links exactly one (see render/gl.hpp).
add_library(cg_imgui_backends STATIC ${glut_backend} ${opengl2_backend})
target_include_directories(cg_imgui_backends PUBLIC ${IMGUI_INCLUDE_DIRS} "${IMGUI_INCLUDEDIR}/backends")
target_link_libraries(cg_imgui_backends PUBLIC PkgConfig::IMGUI GLUT::GLUT)
target_compile_options(cg_imgui_backends PRIVATE -w)  # not our code: its warnings are not ours to fix

add_library(cg_ui STATIC imgui_layer.cpp panel.cpp panel_layout.cpp panel_flow.cpp panel_time.cpp status_strip.cpp)
target_link_libraries(cg_ui PUBLIC cg_engine_core cg_imgui_backends)
