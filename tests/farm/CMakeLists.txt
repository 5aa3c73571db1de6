# The render farm: scripts/farm/slurm-render.sh on a private single-node
# Slurm cluster, and the Kubernetes and Open Job Description templates in
# scripts/farm/ run task by task; each compares its frames with one
# sequential reflect-render run. `ctest -L farm` runs them alone.
set(FARM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../..)

# Needs root and the Debian packages munge, slurmctld, slurmd and
# slurm-client; skipped (77), with a line saying why, where Slurm cannot run.
add_test(NAME farm.slurm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:reflect-render> ${FARM_SOURCE_DIR})
set_tests_properties(farm.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS farm)

# Needs python3 with python3-yaml (skipped, 77, without the latter).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(FARM_PYTHON ${Python3_EXECUTABLE})
else()
  set(FARM_PYTHON python3)
endif()
add_test(NAME farm.templates
  COMMAND ${FARM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/templates_test.py $<TARGET_FILE:reflect-render> ${FARM_SOURCE_DIR})
set_tests_properties(farm.templates PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS farm)
