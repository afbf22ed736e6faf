# The Python package: build/python/carrot, importable with PYTHONPATH=build/python and Debian's
# /usr/bin/python3 (docs/python.md). The extension links the same static libraries as the CLI.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, which has python3-numpy and python3-torch
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (the libraries are not built for it) and no stripping.
pybind11_add_module(carrot_python MODULE NO_EXTRAS module.cc envs.cc)
set_target_properties(carrot_python PROPERTIES OUTPUT_NAME _carrot
                                               LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/carrot)
target_link_libraries(carrot_python PRIVATE carrot_stack carrot_eval carrot_learn)
target_compile_options(carrot_python PRIVATE -Wno-unused-parameter)

foreach(source __init__.py spaces.py)
  configure_file(carrot/${source} ${CMAKE_BINARY_DIR}/python/carrot/${source} COPYONLY)
endforeach()
set(CARROT_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
