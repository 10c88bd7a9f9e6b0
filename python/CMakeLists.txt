# The Python module `ddcodec`: a pure-Python package (python/ddcodec/: arguments, errors,
# docstrings) over the extension `ddcodec._ddcodec` (python/src/: the public C++ API, nothing
# internal). Built into ${PROJECT_BINARY_DIR}/python/ddcodec, importable from there
# (PYTHONPATH=build/python) or installed with `pip install .` (setup.py).
pybind11_add_module(_ddcodec MODULE
  src/module.cc
  src/status_error.cc
  src/arrays.cc
  src/attributes_dict.cc
  src/options_binding.cc
  src/encode_binding.cc
  src/decode_binding.cc
  src/animation_binding.cc
  src/metrics_binding.cc
  src/report_dicts.cc)
# The public API only (include/ddcodec/): the module is a client of the library like any other.
target_link_libraries(_ddcodec PRIVATE ddcodec::ddcodec)
ddc_target_warnings(_ddcodec)

set(DDC_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/ddcodec")
set_target_properties(_ddcodec PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${DDC_PYTHON_PACKAGE_DIR}"
  LIBRARY_OUTPUT_DIRECTORY_RELEASE "${DDC_PYTHON_PACKAGE_DIR}"
  LIBRARY_OUTPUT_DIRECTORY_DEBUG "${DDC_PYTHON_PACKAGE_DIR}"
  LIBRARY_OUTPUT_DIRECTORY_RELWITHDEBINFO "${DDC_PYTHON_PACKAGE_DIR}")

# The package's Python files next to the extension, copied at build time so edits show up.
file(GLOB DDC_PYTHON_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ddcodec/*.py")
set(ddc_python_copies "")
foreach(source IN LISTS DDC_PYTHON_SOURCES)
  get_filename_component(name "${source}" NAME)
  add_custom_command(OUTPUT "${DDC_PYTHON_PACKAGE_DIR}/${name}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${DDC_PYTHON_PACKAGE_DIR}/${name}"
    DEPENDS "${source}" VERBATIM)
  list(APPEND ddc_python_copies "${DDC_PYTHON_PACKAGE_DIR}/${name}")
endforeach()
add_custom_target(ddcodec_python ALL DEPENDS _ddcodec ${ddc_python_copies})

if(DDC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
