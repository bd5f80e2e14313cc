# No include of a higher layer, no folder cycle (docs/architecture.md, "Layers"); and the check
# itself finds planted upward includes.
if(INTENT_PYTHON)
  add_test(NAME layers.includes COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${CMAKE_SOURCE_DIR})
  add_test(NAME layers.self_test COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)
  set_tests_properties(layers.includes layers.self_test PROPERTIES LABELS layers TIMEOUT 60)
endif()
