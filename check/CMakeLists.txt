# The statistical checks every plugin must pass (chi-square goodness of fit, BSDF energy and
# consistency checks), shared by the test suite and `radiant test-plugin`.
add_library(radiant-check STATIC stat/chi2.cpp stat/bsdf_checks.cpp stat/plugin_checks.cpp
  stat/medium_checks.cpp stat/reference_scenes.cpp)
target_link_libraries(radiant-check PUBLIC radiant::core PRIVATE Boost::headers)
target_include_directories(radiant-check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(radiant-check PRIVATE RADIANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
