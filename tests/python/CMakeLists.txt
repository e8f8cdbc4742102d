# The Python package's tests: pytest files (one ctest test each, so ctest -j runs them side by
# side) and the quickstart notebook executed headless. They run the interpreter CMake found
# (Python3_EXECUTABLE, Debian's /usr/bin/python3), with the built package first on PYTHONPATH, the
# built CLI to compare against and the reference data.
set(papilio_python_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "PAPILIO_BINARY=$<TARGET_FILE:papilio>"
  "PAPILIO_SHARED_DIR=${PAPILIO_SHARED_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "MPLBACKEND=Agg")

file(GLOB papilio_pytest_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS papilio_pytest_files)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${papilio_python_env}" TIMEOUT 600 LABELS python)
endforeach()
# Wall times of threads: alone on the machine.
set_tests_properties(python.test_threads PROPERTIES RUN_SERIAL TRUE)

# docs/examples/quickstart.ipynb, every cell executed; a failing cell fails the test. The executed
# copy goes to the build tree: the committed notebook keeps no outputs.
add_test(NAME python.notebook_quickstart
         COMMAND ${Python3_EXECUTABLE} -m nbconvert --to notebook --execute
                 --ExecutePreprocessor.timeout=300 --ExecutePreprocessor.kernel_name=python3
                 --output-dir ${CMAKE_CURRENT_BINARY_DIR} --output quickstart.executed.ipynb
                 ${PROJECT_SOURCE_DIR}/docs/examples/quickstart.ipynb)
set_tests_properties(python.notebook_quickstart PROPERTIES ENVIRONMENT "${papilio_python_env}" TIMEOUT 600 LABELS python)
