# cg_engine_core: scene files and animation, no GL (unit-tested on its own).
find_package(tinyxml2 REQUIRED)
add_library(cg_engine_core STATIC
  scene/loader.cpp
  scene/xml_repair.cpp
  scene/xml_document.cpp
  scene/xml_limits.cpp
  scene/load_context.cpp
  scene/attributes.cpp
  scene/leading_number.cpp
  scene/colour_range.cpp
  scene/xml_balance.cpp
  scene/asset_resolver.cpp
  scene/view.cpp
  scene/lights.cpp
  scene/transforms.cpp
  scene/models.cpp
  anim/evaluate.cpp
  anim/path_frames.cpp
  anim/extent.cpp
  view/heading.cpp
  view/orbit_camera.cpp
  view/fly_camera.cpp
  view/commands.cpp
  view/viewer.cpp
  view/view_rect.cpp
  view/time_window.cpp
  view/input_script.cpp
  view/selection.cpp
  view/live_reload.cpp
  view/frame_times.cpp
  view/scene_outline.cpp
  view/script_player.cpp
  # Scene + animation -> glTF 2.0 (no GL)
  export/cycle.cpp
  export/channels.cpp
  export/node_tree.cpp
  export/assets_export.cpp
  export/scene_export.cpp
  cull/frustum.cpp
  cull/sphere_tree.cpp
  output/png_sequence.cpp
  output/background_sink.cpp
  output/output_names.cpp
  output/inputs_guard.cpp
  # videos (--output NAME.mp4/.webm/.gif) through ffmpeg, and the progress line of long runs
  output/video_format.cpp
  output/video_sink.cpp
  output/video_check.cpp
  output/progress_line.cpp
)
target_include_directories(cg_engine_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cg_engine_core PUBLIC cg_common PRIVATE tinyxml2::tinyxml2 cg_import)

# cg_render: the only code that calls GL. It names gl* functions directly (render/gl.hpp) and
# links no GL library itself: each program below links exactly one.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(GLUT REQUIRED)
find_package(GLEW REQUIRED)
find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)

add_library(cg_render STATIC
  render/view_setup.cpp
  render/gpu_mesh.cpp
  render/gpu_texture.cpp
  render/renderer.cpp
  render/readback.cpp
  render/model_pass.cpp
  render/picking.cpp
  render/highlight.cpp
)
target_link_libraries(cg_render PUBLIC cg_engine_core)

# Headless rendering, twice: through EGL (the engine's --headless, with libGL's dispatch) and
# through OSMesa (the test suite and benchmarks). headless_renderer.cpp is compiled into each so
# that its call to make_headless_context binds to that library's context.
add_library(cg_headless_egl STATIC platform/egl_context.cpp platform/headless_renderer.cpp
  platform/dri_pin.cpp)
target_link_libraries(cg_headless_egl PUBLIC cg_render OpenGL::EGL OpenGL::GL ${CMAKE_DL_LIBS})

add_library(cg_headless_osmesa STATIC platform/osmesa_context.cpp platform/headless_renderer.cpp)
target_link_libraries(cg_headless_osmesa PUBLIC cg_render ${OSMESA_LIBRARY})

# Watching the scene's files for live reload (POSIX, no GL; unit-tested).
add_library(cg_file_watcher STATIC platform/file_watcher.cpp)
target_include_directories(cg_file_watcher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The ImGui panel (ui/): Dear ImGui and its GLUT + OpenGL2 backends.
add_subdirectory(ui)

find_package(X11 REQUIRED)
add_executable(engine main.cpp cli_options.cpp headless_main.cpp platform/glut_window.cpp
  platform/display_check.cpp platform/live_scene.cpp)
target_link_libraries(engine PRIVATE cg_headless_egl GLUT::GLUT GLEW::GLEW OpenGL::GL X11::X11)
target_link_libraries(engine PRIVATE cg_ui cg_file_watcher)

# --export FILE.glb|FILE.gltf (export/ does the work, without GL)
target_sources(engine PRIVATE export_main.cpp)
