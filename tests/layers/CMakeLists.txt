# No include of a higher layer, no folder cycle (docs/architecture.md, "Layers"); and the check
# itself finds planted upward includes.
if(INTENT_PYTHON)
  add_test(NAME layers.includes COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${CMAKE_SOURCE_DIR})
  add_test(NAME layers.self_test COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)
  # No function body over 80 lines beyond those listed when the check came in (a ratchet).
  add_test(NAME layers.function_length
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py ${CMAKE_SOURCE_DIR})
  add_test(NAME layers.function_length_self_test
           COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_function_length.py --self-test)
  set_tests_properties(layers.includes layers.self_test layers.function_length layers.function_length_self_test
                       PROPERTIES LABELS layers TIMEOUT 60)
endif()
