# DDC_BUILD_PYTHON: ON, OFF or AUTO (the default at top level: ON when Python 3 with its
# development files, pybind11 and numpy are found; Debian: python3-dev, pybind11-dev,
# python3-numpy). ON without them is an error; embedders get OFF unless they ask.
if(DDC_TOP_LEVEL)
  set(DDC_BUILD_PYTHON AUTO CACHE STRING "Build the Python module: ON, OFF or AUTO")
else()
  set(DDC_BUILD_PYTHON OFF CACHE STRING "Build the Python module: ON, OFF or AUTO")
endif()
set_property(CACHE DDC_BUILD_PYTHON PROPERTY STRINGS ON OFF AUTO)

set(DDC_PYTHON_ENABLED OFF)
if(NOT DDC_BUILD_PYTHON STREQUAL "OFF")
  # Debian's interpreter, the one python3-numpy and pybind11-dev are built for, unless the caller
  # names another (setup.py passes the interpreter running it); a python3 first on PATH (pyenv,
  # conda) often lacks numpy.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
    execute_process(COMMAND "${Python_EXECUTABLE}" -c "import numpy"
      RESULT_VARIABLE ddc_numpy_missing OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND AND ddc_numpy_missing EQUAL 0)
    set(DDC_PYTHON_ENABLED ON)
    message(STATUS "ddcodec: Python module for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
  elseif(DDC_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "DDC_BUILD_PYTHON=ON needs Python 3 with development files, pybind11 and "
      "numpy for ${Python_EXECUTABLE} (Debian: python3-dev pybind11-dev python3-numpy)")
  else()
    message(STATUS "ddcodec: no Python module (needs python3-dev, pybind11-dev, python3-numpy)")
  endif()
endif()
