# Dear ImGui's backends come with Debian's libimgui-dev as sources among its examples
# (/usr/share/doc/libimgui-dev/examples/backends/), to be compiled by the program that uses them;
# the project compiles them from there and never copies them in. libimgui-dev 1.86 ships them as
# plain .cpp files, but Debian's packaging compresses files under /usr/share/doc with gzip unless
# a package opts out, so NAME.cpp.gz is accepted too: it is unpacked into OUT_DIR at configure
# time (rewritten only when its content changes, and again whenever the .gz changes).
#
#   cg_imgui_backend_source(<variable> <file name> <folder> <out folder>)
# sets <variable> to the path of the source to compile, or stops with a message saying what to
# install.
function(cg_imgui_backend_source variable name folder out_folder)
  if(EXISTS "${folder}/${name}")
    set(${variable} "${folder}/${name}" PARENT_SCOPE)
    return()
  endif()
  if(NOT EXISTS "${folder}/${name}.gz")
    message(FATAL_ERROR
      "Dear ImGui's ${name} is not in ${folder} (neither as it is nor as ${name}.gz): install "
      "libimgui-dev (scripts/install-deps.sh), or set CG_IMGUI_BACKENDS_DIR to the folder that "
      "holds the backends")
  endif()
  find_program(CG_GZIP gzip)
  if(NOT CG_GZIP)
    message(FATAL_ERROR "${folder}/${name}.gz needs gzip to unpack, and there is no gzip")
  endif()
  file(MAKE_DIRECTORY "${out_folder}")
  execute_process(COMMAND "${CG_GZIP}" -dc "${folder}/${name}.gz"
                  OUTPUT_FILE "${out_folder}/${name}.unpacked" RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "could not unpack ${folder}/${name}.gz (gzip said: ${status})")
  endif()
  configure_file("${out_folder}/${name}.unpacked" "${out_folder}/${name}" COPYONLY)
  file(REMOVE "${out_folder}/${name}.unpacked")
  if(NOT CMAKE_SCRIPT_MODE_FILE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${folder}/${name}.gz")
  endif()
  set(${variable} "${out_folder}/${name}" PARENT_SCOPE)
endfunction()
