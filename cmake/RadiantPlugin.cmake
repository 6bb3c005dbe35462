# radiant_add_plugin(NAME SOURCES src... [LIBS lib...])
# Builds one plugin as a shared library named NAME.so in the plugin folder. The file name is the
# plugin name, which is how the registry finds a plugin without opening the others.
function(radiant_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(plugin_${name} MODULE ${ARG_SOURCES})
  target_link_libraries(plugin_${name} PRIVATE radiant::core ${ARG_LIBS})
  set_target_properties(plugin_${name} PROPERTIES
    OUTPUT_NAME ${name} PREFIX "" SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${RADIANT_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden)
  target_compile_definitions(plugin_${name} PRIVATE RADIANT_PLUGIN_NAME="${name}")
  set_property(GLOBAL APPEND PROPERTY RADIANT_PLUGINS plugin_${name})
endfunction()
