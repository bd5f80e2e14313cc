# docs/api.md checked against the real intentd's /openapi.json and schemas/.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME docs.api_reference
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_api_docs.py $<TARGET_FILE:intentd> ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs.api_reference PROPERTIES LABELS docs TIMEOUT 60)
endif()
if(Python3_FOUND)
  add_test(NAME docs.site_example
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_site_example.py $<TARGET_FILE:intentd> ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs.site_example PROPERTIES LABELS docs TIMEOUT 60)
endif()
