# The Python client (clients/python) against a real intentd, with INTENT_PYTHON (tests/).
if(NOT INTENT_PYTHON)
  message(STATUS "python3 not found: the Python client tests are not registered")
  return()
endif()
set(intent_python ${INTENT_PYTHON})

foreach(part rest stream)
  add_test(NAME python.client_${part}
           COMMAND ${intent_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_client.py
                   $<TARGET_FILE:intentd> ${CMAKE_SOURCE_DIR} ${part})
  set_tests_properties(python.client_${part} PROPERTIES LABELS "python;server" SKIP_RETURN_CODE 77 TIMEOUT 60)
endforeach()

# The client's type hints hold (mypy --strict, settings in clients/python/pyproject.toml);
# skipped where Debian's mypy is not installed.
add_test(NAME python.client_types
         COMMAND sh -c "${intent_python} -m mypy --version >/dev/null 2>&1 || { echo 'SKIP: mypy is not installed (apt-get install mypy)'; exit 77; }; cd ${CMAKE_SOURCE_DIR}/clients/python && ${intent_python} -m mypy --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/mypy_cache intent_client")
set_tests_properties(python.client_types PROPERTIES LABELS python SKIP_RETURN_CODE 77 TIMEOUT 120)
