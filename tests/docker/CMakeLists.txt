# docker/: what can be run of the deployment without a Docker engine, fast. The deployment
# itself (engine, image build, the compose sites checked from outside) is
# scripts/deploy-check.sh, minutes long and not part of CTest (docs/deploy.md).
# INTENT_PYTHON (tests/): PyYAML comes with docker-compose from apt.
if(NOT INTENT_PYTHON)
  return()
endif()
set(intent_python ${INTENT_PYTHON})
# The build stage's scripts/setup.sh step, run (dry) on exactly what the Dockerfile copies before
# it; and on the Dockerfile of before issue 16, which copied setup.sh alone, it fails as
# `docker build` did (setup.sh's `cd web`).
add_test(NAME docker.build_stage_inputs
         COMMAND ${intent_python} ${CMAKE_CURRENT_SOURCE_DIR}/build_stage_inputs.py ${CMAKE_SOURCE_DIR})
add_test(NAME docker.build_stage_inputs_refuses_old_dockerfile
         COMMAND ${intent_python} ${CMAKE_CURRENT_SOURCE_DIR}/build_stage_inputs.py ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/Dockerfile.before-issue16)
set_tests_properties(docker.build_stage_inputs_refuses_old_dockerfile PROPERTIES
                     PASS_REGULAR_EXPRESSION "cd: web: No such file or directory")
add_test(NAME docker.compose_config COMMAND ${intent_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_compose.py ${CMAKE_SOURCE_DIR})
# The runtime stage's libraries: intentd starts on the copy alone.
add_test(NAME docker.runtime_libraries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_libraries.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:intentd>)
add_test(NAME docker.cyclonedds_config COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_cyclonedds.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(docker.build_stage_inputs docker.build_stage_inputs_refuses_old_dockerfile docker.compose_config
                     docker.runtime_libraries docker.cyclonedds_config
                     PROPERTIES LABELS docker SKIP_RETURN_CODE 77 TIMEOUT 60)
# Copies 150 libraries (about 200 MB) and asks dpkg about each: over a minute on a loaded machine.
set_tests_properties(docker.runtime_libraries PROPERTIES TIMEOUT 240)
