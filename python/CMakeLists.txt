# The Python module `radiant` (pybind11, from Debian's pybind11-dev; see docs/python.md). Built
# with the rest of the project when Python's headers and pybind11 are there, so that the wheel
# tools/setup.sh packages reuses this build; `pip install .` builds only this target and what
# it loads.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "radiant: no Python module (needs Python's headers and pybind11)")
  return()
endif()

pybind11_add_module(_radiant MODULE src/module.cpp)
target_link_libraries(_radiant PRIVATE radiant::core TBB::tbb ${CMAKE_DL_LIBS})
# The module opens plugins by name at run time; building it builds them.
get_property(plugins GLOBAL PROPERTY RADIANT_PLUGINS)
add_dependencies(_radiant ${plugins} radiant-images)
# In the wheel: radiant/_radiant*.so, the core in radiant/lib, plugins in
# radiant/lib/radiant/plugins (where the core looks beside itself), the OCIO config in
# radiant/share/radiant/ocio.
set_target_properties(_radiant PROPERTIES INSTALL_RPATH "$ORIGIN/lib")
install(TARGETS _radiant LIBRARY DESTINATION radiant COMPONENT python)
install(TARGETS radiant-core radiant-images LIBRARY DESTINATION radiant/lib COMPONENT python)
install(TARGETS ${plugins} LIBRARY DESTINATION radiant/lib/radiant/plugins COMPONENT python)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ocio/ DESTINATION radiant/share/radiant/ocio
        COMPONENT python)

if(RADIANT_TESTS)
  # pytest in a fresh venv, from the wheel tools/setup.sh made (no rebuild, no registry).
  add_test(NAME python.pytest
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/run.sh ${Python_EXECUTABLE}
                   ${CMAKE_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 600)
  # The fuzz target of load_dict (fuzz/load_dict.py, atheris) on the same wheel: its
  # regressions replayed and a short fuzz in every test run.
  set(fuzz_python bash ${PROJECT_SOURCE_DIR}/tools/fuzz.sh --dir ${CMAKE_BINARY_DIR}/fuzz-python)
  add_test(NAME fuzz.replay_load_dict COMMAND ${fuzz_python} --replay load_dict)
  add_test(NAME fuzz.smoke_load_dict COMMAND ${fuzz_python} --smoke 30 load_dict)
  set_tests_properties(fuzz.replay_load_dict fuzz.smoke_load_dict PROPERTIES TIMEOUT 600
    ENVIRONMENT "RADIANT_WHEELHOUSE=${CMAKE_BINARY_DIR}/wheelhouse" RESOURCE_LOCK fuzz_python)
endif()
