# The generated documentation is current.
if(NOT TARGET granoo)
  return()
endif()
add_test(NAME docs.plugins_reference
  COMMAND ${CMAKE_COMMAND} -DGRANOO=$<TARGET_FILE:granoo>
          -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/plugins.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckPluginsReference.cmake)
set_tests_properties(docs.plugins_reference PROPERTIES LABELS docs TIMEOUT 30)

# docs/tutorial.md followed word for word (RunTutorial.py): cooks a 2000-element cylinder and
# runs the tension example on it (about 20 s on one core).
find_program(GRANOO_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GRANOO_SYSTEM_PYTHON AND TARGET cooker)
  add_test(NAME docs.tutorial
    COMMAND ${GRANOO_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/RunTutorial.py
            --tutorial ${PROJECT_SOURCE_DIR}/docs/tutorial.md --source ${PROJECT_SOURCE_DIR}
            --build ${PROJECT_BINARY_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/tutorial)
  set_tests_properties(docs.tutorial PROPERTIES LABELS docs TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
