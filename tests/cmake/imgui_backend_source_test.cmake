# Checks engine/ui/ImGuiBackends.cmake on made-up folders: a backend shipped as it is is used in
# place, one shipped as .gz is unpacked (to the same text), and a missing one stops the
# configure with a message naming libimgui-dev.
#   cmake -DWORK=<scratch folder> -DMODULE=<ImGuiBackends.cmake> -P imgui_backend_source_test.cmake
include("${MODULE}")

if(CASE STREQUAL "missing")
  cg_imgui_backend_source(source imgui_impl_glut.cpp "${WORK}/empty" "${WORK}/out")
  return()
endif()

find_program(GZIP gzip REQUIRED)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/plain" "${WORK}/zipped" "${WORK}/empty")
set(text "// a backend\nint backend() { return 186; }\n")
file(WRITE "${WORK}/plain/imgui_impl_glut.cpp" "${text}")
file(WRITE "${WORK}/zipped/imgui_impl_glut.cpp" "${text}")
execute_process(COMMAND "${GZIP}" -9 "${WORK}/zipped/imgui_impl_glut.cpp" RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT EXISTS "${WORK}/zipped/imgui_impl_glut.cpp.gz")
  message(FATAL_ERROR "could not make the .gz fixture")
endif()

cg_imgui_backend_source(plain imgui_impl_glut.cpp "${WORK}/plain" "${WORK}/out")
if(NOT plain STREQUAL "${WORK}/plain/imgui_impl_glut.cpp")
  message(FATAL_ERROR "a plain backend should be compiled where it is, got ${plain}")
endif()

cg_imgui_backend_source(unpacked imgui_impl_glut.cpp "${WORK}/zipped" "${WORK}/out")
if(NOT unpacked STREQUAL "${WORK}/out/imgui_impl_glut.cpp")
  message(FATAL_ERROR "a .gz backend should be unpacked into the out folder, got ${unpacked}")
endif()
file(READ "${unpacked}" got)
if(NOT got STREQUAL text)
  message(FATAL_ERROR "the unpacked backend differs from what was packed: ${got}")
endif()

execute_process(COMMAND "${CMAKE_COMMAND}" -DCASE=missing -DWORK=${WORK} -DMODULE=${MODULE}
                        -P "${CMAKE_CURRENT_LIST_FILE}"
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "install libimgui-dev")
  message(FATAL_ERROR "a missing backend should stop with a message naming libimgui-dev; got ${status}: ${err}")
endif()
file(REMOVE_RECURSE "${WORK}")
message(STATUS "imgui backend sources: plain, .gz and missing all handled")
