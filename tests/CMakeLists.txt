find_package(GTest REQUIRED)
include(GoogleTest)

# The course staff's scenes and screenshots live outside the project (never copied in); tests
# that need them skip, saying why, when this folder is absent (and fail where CI=true:
# support/missing_tool.hpp).
set(CG_OFFICIAL_DIR "${PROJECT_SOURCE_DIR}/../shared/official" CACHE PATH
    "Folder with the staff's phase_1..phase_4 test scenes")

add_library(cg_test_support STATIC support/process.cpp support/paths.cpp support/limits.cpp)
target_include_directories(cg_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cg_test_support PUBLIC GTest::gtest)
target_compile_definitions(cg_test_support PRIVATE
  CG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CG_BINARY_DIR="${PROJECT_BINARY_DIR}"
  CG_OFFICIAL_DIR="${CG_OFFICIAL_DIR}")
# Sanitized builds reserve terabytes of address space: memory limits (support/limits.hpp) are off.
if(CG_SANITIZE)
  target_compile_definitions(cg_test_support PRIVATE CG_SANITIZED=1)
endif()

# Unit tests of the pure core: every tests/unit/*_test.cpp.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(unit_tests ${unit_sources})
target_link_libraries(unit_tests PRIVATE cg_primitives cg_engine_core cg_test_support GTest::gtest_main)
target_link_libraries(unit_tests PRIVATE cg_file_watcher cg_test_fixtures)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
target_link_libraries(unit_tests PRIVATE PkgConfig::SPNG)  # png_write_test decodes strictly

# Command-line tests run the real executables: every tests/cli/*_test.cpp.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
add_executable(cli_tests ${cli_sources})
target_link_libraries(cli_tests PRIVATE cg_common cg_test_support GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  CG_GENERATOR_EXE="$<TARGET_FILE:generator>"
  CG_ENGINE_EXE="$<$<TARGET_EXISTS:engine>:$<TARGET_FILE:engine>>")
add_dependencies(cli_tests generator)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
# The video tests (cli/video_cli_test.cpp) make models and compare decoded frames.
target_link_libraries(cli_tests PRIVATE cg_test_fixtures)

# Golden-image tests: render scenes of the project's own through OSMesa and compare with the
# reviewed PNGs in tests/golden/. Re-bless (after looking at the new images): CG_BLESS=1 ctest -L golden
add_library(cg_test_fixtures STATIC support/image_compare.cpp support/model_fixtures.cpp support/layout_writers.cpp
  support/xvfb.cpp)
target_link_libraries(cg_test_fixtures PUBLIC cg_test_support cg_primitives cg_common)
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
add_executable(render_tests ${render_sources})
target_link_libraries(render_tests PRIVATE cg_headless_osmesa cg_test_fixtures GTest::gtest_main)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS golden)

# Conformance with the staff's screenshots (../shared/official), models made by the generator.
file(GLOB conformance_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/*_test.cpp)
add_executable(conformance_tests ${conformance_sources})
target_link_libraries(conformance_tests PRIVATE cg_headless_osmesa cg_test_fixtures GTest::gtest_main)
target_compile_definitions(conformance_tests PRIVATE CG_GENERATOR_EXE="$<TARGET_FILE:generator>")
add_dependencies(conformance_tests generator)
gtest_discover_tests(conformance_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS conformance)

# The real window under Xvfb, driven by an input script and by xdotool.
file(GLOB window_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/window/*_test.cpp)
add_executable(window_tests ${window_sources})
target_link_libraries(window_tests PRIVATE cg_headless_osmesa cg_test_fixtures GTest::gtest_main)
target_compile_definitions(window_tests PRIVATE CG_ENGINE_EXE="$<TARGET_FILE:engine>")
add_dependencies(window_tests engine)
gtest_discover_tests(window_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS window RUN_SERIAL TRUE)

# The build's own logic: where Dear ImGui's backend sources come from (plain or .gz).
add_test(NAME imgui_backend_sources_plain_gzipped_or_missing
         COMMAND ${CMAKE_COMMAND} -DWORK=${PROJECT_BINARY_DIR}/test-scratch/imgui-backends
                 -DMODULE=${PROJECT_SOURCE_DIR}/engine/ui/ImGuiBackends.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/imgui_backend_source_test.cmake)
set_tests_properties(imgui_backend_sources_plain_gzipped_or_missing PROPERTIES LABELS build)
# glTF: every file the generator and `engine --export` write is run through the Khronos
# glTF-Validator (pinned in tests/gltf_validator, installed by npm ci into the build folder by the
# gltf_validator_install fixture) and must have no error and no warning.
add_test(NAME gltf_validator_install
  COMMAND ${CMAKE_COMMAND} -DDEST=${PROJECT_BINARY_DIR}/gltf-validator
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator/install.cmake)
set_tests_properties(gltf_validator_install PROPERTIES FIXTURES_SETUP gltf_tools LABELS gltf)
# Independent players of the exports (tests/player, tests/gltf/player_test.cpp): three.js's
# AnimationMixer in node (pinned by its own lock file, installed by the gltf_player_install
# fixture) and, where it is installed, Blender's importer run headless, each compared with the
# engine's world matrices, which world_matrices prints.
add_executable(world_matrices player/world_matrices.cpp)
target_link_libraries(world_matrices PRIVATE cg_engine_core)
add_test(NAME gltf_player_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/player/install.sh ${PROJECT_BINARY_DIR})
# One fixture for both installs: a list of fixtures does not survive gtest_discover_tests'
# PROPERTIES (it is split into words, and the properties after it are lost).
set_tests_properties(gltf_player_install PROPERTIES FIXTURES_SETUP gltf_tools LABELS gltf)
file(GLOB gltf_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gltf/*_test.cpp)
add_executable(gltf_tests ${gltf_sources})
target_link_libraries(gltf_tests PRIVATE cg_test_fixtures GTest::gtest_main)
target_compile_definitions(gltf_tests PRIVATE CG_GENERATOR_EXE="$<TARGET_FILE:generator>"
  CG_ENGINE_EXE="$<TARGET_FILE:engine>" CG_WORLD_MATRICES_EXE="$<TARGET_FILE:world_matrices>")
add_dependencies(gltf_tests generator engine world_matrices example_models)
gtest_discover_tests(gltf_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS gltf FIXTURES_REQUIRED gltf_tools TIMEOUT 600)

# The web viewer (web/) in headless Chromium, each screenshot compared with the engine's frame of
# the same scene, time and size. The fixture installs three.js and puppeteer-core from their lock
# files (npm ci, into the build folder); the suite runs as one test, as it shares one browser.
add_test(NAME browser_install
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/install.sh ${PROJECT_BINARY_DIR})
set_tests_properties(browser_install PROPERTIES FIXTURES_SETUP browser LABELS browser)
add_executable(browser_tests browser/browser_test.cpp)
target_link_libraries(browser_tests PRIVATE cg_test_fixtures GTest::gtest_main)
target_compile_definitions(browser_tests PRIVATE CG_GENERATOR_EXE="$<TARGET_FILE:generator>"
  CG_ENGINE_EXE="$<TARGET_FILE:engine>")
add_dependencies(browser_tests generator engine example_models)
add_test(NAME browser COMMAND browser_tests)
set_tests_properties(browser PROPERTIES LABELS browser FIXTURES_REQUIRED browser TIMEOUT 900)
# The web viewer's own logic in node (URL parameters, the static server); skips without node
# (fails where CI=true, as CI runs it).
add_test(NAME web_unit
  COMMAND sh -c "command -v node >/dev/null || { if [ \"$CI\" = true ]; then echo 'node is not installed, and CI=true: failing instead of skipping'; exit 1; fi; echo 'node is not installed'; exit 77; }; exec node --test \"$0/params.test.mjs\" \"$0/serve.test.mjs\" \"$0/scene-reader.test.mjs\""
          ${PROJECT_SOURCE_DIR}/web/test)
set_tests_properties(web_unit PROPERTIES LABELS web SKIP_RETURN_CODE 77)
