# Golden data (golden.py): the product's outputs on frozen inputs, compared record by record.
# Regenerate after an intended change: tests/golden/golden.py update --bin build/bin
add_executable(intent-golden-demo demo_snapshots.cpp)
target_link_libraries(intent-golden-demo PRIVATE intent_server intent_warnings)

if(INTENT_PYTHON)
  foreach(golden pets_mono pets_multi pets_frames wildtrack eth_ucy_posteriors demo_snapshots)
    add_test(NAME golden.${golden}
             COMMAND ${INTENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/golden.py check ${golden}
                     --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --data ${INTENT_DATA_DIR})
    set_tests_properties(golden.${golden} PROPERTIES LABELS golden SKIP_RETURN_CODE 77 TIMEOUT 120)
  endforeach()
endif()
