# docker/: the compose files validated by Debian's docker-compose (no engine needed) and the
# Dockerfile's build stage checked against what CI runs. INTENT_PYTHON (tests/): PyYAML comes
# with docker-compose from apt.
if(NOT INTENT_PYTHON)
  return()
endif()
set(intent_python ${INTENT_PYTHON})
add_test(NAME docker.compose_config COMMAND ${intent_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_compose.py ${CMAKE_SOURCE_DIR})
add_test(NAME docker.dockerfile_matches_ci COMMAND ${intent_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_dockerfile.py ${CMAKE_SOURCE_DIR})
# The runtime stage's package list for the real programs: their libraries' runtime packages
# (intent-eval links OpenCV), never a -dev package.
add_test(NAME docker.runtime_packages
         COMMAND sh -c "out=$(${CMAKE_SOURCE_DIR}/docker/runtime-packages.sh $<TARGET_FILE:intentd> $<TARGET_FILE:intent-eval>) && echo \"$out\" && echo \"$out\" | grep -qx 'libstdc++6' && echo \"$out\" | grep -q '^libopencv-core[0-9]' && ! echo \"$out\" | grep -- '-dev$'")
add_test(NAME docker.cyclonedds_config COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_cyclonedds.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(docker.compose_config docker.dockerfile_matches_ci docker.runtime_packages docker.cyclonedds_config
                     PROPERTIES LABELS docker SKIP_RETURN_CODE 77 TIMEOUT 60)
