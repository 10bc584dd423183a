# The primitives are a library so the tests can call them without the command line.
add_library(cg_primitives STATIC primitives/plane_box.cpp primitives/round.cpp)
target_include_directories(cg_primitives PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cg_primitives PUBLIC cg_common)

add_executable(generator main.cpp commands.cpp)
target_link_libraries(generator PRIVATE cg_primitives)
