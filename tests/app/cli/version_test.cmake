# tests/app/version_test.cmake: PROGRAM --version exits 0 printing exactly VERSION (CMake's PROJECT_VERSION).
# cmake -DPROGRAM=path -DVERSION=x.y.z -P version_test.cmake
execute_process(COMMAND ${PROGRAM} --version RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${out}" printed)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --version exited with ${status}: ${err}")
endif()
if(NOT printed STREQUAL VERSION)
  message(FATAL_ERROR "${PROGRAM} --version printed '${printed}', expected '${VERSION}' (project(prosodb VERSION))")
endif()
message(STATUS "${PROGRAM} --version: ${printed}")
