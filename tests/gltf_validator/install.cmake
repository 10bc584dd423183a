# Installs the pinned Khronos glTF-Validator (package.json and package-lock.json beside this
# file) into DEST with `npm ci`: once, and again whenever the lock file changes. Run by ctest as
# the fixture the glTF validation tests need:
#   cmake -DDEST=<build>/gltf-validator -P tests/gltf_validator/install.cmake
# Where node or npm is missing it installs nothing and says so; the tests then skip, saying why
# (scripts/install-deps.sh installs both).
cmake_minimum_required(VERSION 3.18)
set(here ${CMAKE_CURRENT_LIST_DIR})
find_program(NODE node)
find_program(NPM npm)
if(NOT NODE OR NOT NPM)
  message(STATUS "gltf-validator: node or npm is not installed; the glTF validation tests will skip")
  return()
endif()
file(MAKE_DIRECTORY ${DEST})
file(COPY ${here}/package.json ${here}/package-lock.json ${here}/validate.mjs DESTINATION ${DEST})
set(stamp ${DEST}/installed-lock.json)
set(fresh TRUE)
if(EXISTS ${stamp} AND EXISTS ${DEST}/node_modules/gltf-validator/package.json)
  file(READ ${stamp} old)
  file(READ ${here}/package-lock.json new)
  if(old STREQUAL new)
    set(fresh FALSE)
  endif()
endif()
if(fresh)
  execute_process(COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error
                  WORKING_DIRECTORY ${DEST} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "gltf-validator: npm ci failed (${status}) in ${DEST}")
  endif()
  file(COPY_FILE ${here}/package-lock.json ${stamp})
endif()
message(STATUS "gltf-validator: ready in ${DEST}")
