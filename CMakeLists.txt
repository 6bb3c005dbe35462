cmake_minimum_required(VERSION 3.22)
project(radiant VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# tools/clang_syntax.py compiles the tests and benchmarks with clang from this list.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Program in build/bin, core library in build/lib, plugins in build/lib/radiant/plugins.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(RADIANT_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/radiant/plugins)
set(CMAKE_BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")

find_package(PkgConfig REQUIRED)
# The CMake configs of OpenImageIO and OpenColorIO on Debian 12 are broken; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
pkg_check_modules(OpenEXR REQUIRED IMPORTED_TARGET OpenEXR)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(assimp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(Boost REQUIRED)

# One set of warnings for every target of the project; radiant_apply_warnings (at the end)
# links it into each target that the folders below define. Unused parameters are allowed: the
# interfaces' default methods ignore theirs.
add_library(radiant-warnings INTERFACE)
target_compile_options(radiant-warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)
# The clang build of the tests (fuzz.clang_build) makes them errors.
option(RADIANT_WERROR "Treat the project's warnings as errors" OFF)
if(RADIANT_WERROR)
  target_compile_options(radiant-warnings INTERFACE -Werror)
endif()

set(RADIANT_INSTALL_PLUGINS ON)
include(cmake/RadiantPlugin.cmake)

add_subdirectory(core)
add_subdirectory(check)
add_subdirectory(materials)
add_subdirectory(integrators)
add_subdirectory(plugins)

# The SDK: `cmake --install build --prefix P` gives P/lib/cmake/radiant for find_package(radiant).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/radiantConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/radiantConfig.cmake INSTALL_DESTINATION lib/cmake/radiant)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/radiantConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(EXPORT radiantTargets NAMESPACE radiant:: DESTINATION lib/cmake/radiant)
install(FILES ${CMAKE_BINARY_DIR}/cmake/radiantConfig.cmake
  ${CMAKE_BINARY_DIR}/cmake/radiantConfigVersion.cmake cmake/RadiantPlugin.cmake
  DESTINATION lib/cmake/radiant)

# The validation scenes and their Mitsuba references, for `radiant test-plugin` on integrators.
install(DIRECTORY scenes DESTINATION share/radiant)
install(DIRECTORY tests/hard DESTINATION share/radiant/tests)

option(RADIANT_BENCHMARKS "Build the benchmark program (Google Benchmark)" ON)
if(RADIANT_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

option(RADIANT_TESTS "Build the test suite" ON)
if(RADIANT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# Fuzz targets and their regression replays (see docs/robustness.md).
add_subdirectory(fuzz)

# The Python module; the sanitizer presets leave it out (an ASan module cannot load into a
# Python without ASan).
option(RADIANT_PYTHON "Build the Python module (needs Python's headers and pybind11)" ON)
if(RADIANT_PYTHON)
  add_subdirectory(python)
endif()

# Links radiant-warnings into every compiled target of `dir` and its subfolders.
function(radiant_apply_warnings dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY|STATIC_LIBRARY|OBJECT_LIBRARY)$")
      target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:radiant-warnings>)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir ${subdirs})
    radiant_apply_warnings(${subdir})
  endforeach()
endfunction()
radiant_apply_warnings(${PROJECT_SOURCE_DIR})
