# docs/api.md checked against the real intentd's /openapi.json and schemas/.
if(INTENT_PYTHON)
  add_test(NAME docs.api_reference
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_api_docs.py $<TARGET_FILE:intentd> ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs.api_reference PROPERTIES LABELS docs TIMEOUT 60)
  add_test(NAME docs.site_example
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_site_example.py $<TARGET_FILE:intentd> ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs.site_example PROPERTIES LABELS docs TIMEOUT 60)
endif()
