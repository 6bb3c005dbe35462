# radiant_add_plugin(NAME SOURCES src... [LIBS lib...])
# Builds one plugin as a shared library NAME.so in RADIANT_PLUGIN_DIR (default: plugins/ in the
# build folder). The file name is the plugin name, which is how the registry finds a plugin
# without opening the others; RADIANT_EXPORT_PLUGIN stamps the plugin ABI version into it.
# Used for radiant's own plugins and, through find_package(radiant), for out-of-tree ones.
if(NOT DEFINED RADIANT_PLUGIN_DIR)
  set(RADIANT_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
endif()

function(radiant_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(plugin_${name} MODULE ${ARG_SOURCES})
  target_link_libraries(plugin_${name} PRIVATE radiant::core ${ARG_LIBS})
  target_compile_features(plugin_${name} PRIVATE cxx_std_20)
  set_target_properties(plugin_${name} PROPERTIES
    OUTPUT_NAME ${name} PREFIX "" SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${RADIANT_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden)
  target_compile_definitions(plugin_${name} PRIVATE RADIANT_PLUGIN_NAME="${name}")
  set_property(GLOBAL APPEND PROPERTY RADIANT_PLUGINS plugin_${name})
  if(RADIANT_INSTALL_PLUGINS)
    # Installed plugins sit in lib/radiant/plugins and find the core two folders up.
    set_target_properties(plugin_${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS plugin_${name} LIBRARY DESTINATION lib/radiant/plugins)
  endif()
endfunction()
