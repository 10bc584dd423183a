# cg_engine_core: scene files and animation, no GL (unit-tested on its own).
find_package(tinyxml2 REQUIRED)
add_library(cg_engine_core STATIC
  scene/loader.cpp
  anim/evaluate.cpp
)
target_include_directories(cg_engine_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cg_engine_core PUBLIC cg_common PRIVATE tinyxml2::tinyxml2)
