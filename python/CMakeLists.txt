# The Python package `papilio` (pybind11): the extension module papilio._papilio built from
# python/src over the library's public headers, and the pure-Python files of python/papilio copied
# beside it, so that build/python is importable (PYTHONPATH=build/python python3 -c "import papilio").
# `cmake --install` puts the package in Python's site-packages (PAPILIO_PYTHON_INSTALL_DIR).
file(GLOB papilio_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The module backs its own large blocks with transparent huge pages, as the executable does
# (app/huge_pages.cpp: a first touch of each 4 KiB page costs ~14 us on the VMs papilio runs on,
# which doubled papilio.read's time). Compiled with the module's hidden visibility, the replaced
# operator new binds inside the module only: Python's and numpy's allocations are untouched.
pybind11_add_module(papilio_python MODULE ${papilio_python_sources} ${PROJECT_SOURCE_DIR}/app/huge_pages.cpp)
set(papilio_python_dir ${PROJECT_BINARY_DIR}/python/papilio)
set_target_properties(papilio_python PROPERTIES OUTPUT_NAME _papilio LIBRARY_OUTPUT_DIRECTORY ${papilio_python_dir})
target_link_libraries(papilio_python PRIVATE papilio::papilio papilio_warnings)

file(GLOB papilio_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/papilio/*)
foreach(file IN LISTS papilio_python_files)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${papilio_python_dir}/${name} COPYONLY)
endforeach()

install(TARGETS papilio_python LIBRARY DESTINATION ${PAPILIO_PYTHON_INSTALL_DIR}/papilio COMPONENT python)
install(FILES ${papilio_python_files} DESTINATION ${PAPILIO_PYTHON_INSTALL_DIR}/papilio COMPONENT python)
