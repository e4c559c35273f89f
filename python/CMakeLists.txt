# The Python module `hnav` (pybind11): one extension `hnav._hnav` with a submodule per bound system, and the pure
# Python package python/hnav/ around it. `cmake --build` puts both in <build>/python/hnav, the directory the pytest
# suite (tests/python) puts on PYTHONPATH; `pip install .` (setup.py) builds the same target and copies it.
# A system is bound when its module is built (HNAV_HAVE_<MODULE>); core (hnav.map) always is.
set(bindings module.cpp convert.cpp map_bindings.cpp)
set(bound_modules core)
# module → its binding files
foreach(entry tsp:tsp_bindings explore:explore_bindings,explore_options features:features_bindings
              directions:directions_bindings)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 module)
  list(GET parts 1 stems)
  string(TOUPPER ${module} upper)
  if(HNAV_HAVE_${upper})
    string(REPLACE "," ";" stems ${stems})
    list(TRANSFORM stems APPEND .cpp)
    list(APPEND bindings ${stems})
    list(APPEND bound_modules ${module})
  endif()
endforeach()
list(TRANSFORM bindings PREPEND src/)

# NO_EXTRAS: no link-time optimisation (it would cost more build time than the bindings save at run time).
pybind11_add_module(hnav_python MODULE NO_EXTRAS ${bindings})
set_target_properties(hnav_python PROPERTIES OUTPUT_NAME _hnav CXX_VISIBILITY_PRESET hidden
                                             LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/hnav)
target_include_directories(hnav_python PRIVATE src)
target_link_libraries(hnav_python PRIVATE hnav_options)
target_compile_definitions(hnav_python PRIVATE HNAV_VERSION="${PROJECT_VERSION}")
hnav_have_definitions(hnav_python PRIVATE)
# A shared object can link the static libraries only when they are position-independent; only the libraries the
# module links are compiled so (the executables' other libraries are left as they are).
set(pic_libraries "")
foreach(module IN LISTS bound_modules)
  target_link_libraries(hnav_python PRIVATE hnav::${module})
  list(APPEND pic_libraries hnav_${module})
  get_property(deps GLOBAL PROPERTY HNAV_MODULE_DEPS_${module})
  foreach(dep IN LISTS deps)
    list(APPEND pic_libraries hnav_${dep})
  endforeach()
endforeach()
list(REMOVE_DUPLICATES pic_libraries)
set_target_properties(${pic_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hnav/*.py)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(TARGET hnav_python POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} $<TARGET_FILE_DIR:hnav_python>/${name})
endforeach()
set(HNAV_PYTHON_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
