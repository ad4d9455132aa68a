# docs/plugins.md is generated from the plugins' declarations: fails when it is stale.
#   cmake -DGRANOO=<granoo> -DREFERENCE=<docs/plugins.md> -P CheckPluginsReference.cmake
execute_process(COMMAND ${GRANOO} plugins --markdown OUTPUT_VARIABLE generated
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "granoo plugins --markdown exited with ${status}")
endif()
file(READ ${REFERENCE} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR
    "${REFERENCE} is stale: it differs from the plugins' declarations (a plugin or an attribute "
    "was added or changed). Refresh it from the repository root with\n"
    "  build/bin/granoo plugins --markdown > docs/plugins.md\n"
    "and commit it.")
endif()
message(STATUS "${REFERENCE} matches granoo plugins --markdown")
