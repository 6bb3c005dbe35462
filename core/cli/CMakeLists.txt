add_executable(radiant main.cpp commands.cpp converge.cpp progress.cpp test_plugin.cpp)
target_compile_definitions(radiant PRIVATE RADIANT_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
target_link_libraries(radiant PRIVATE radiant::core radiant-check CLI11::CLI11 TBB::tbb)
set_target_properties(radiant PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib"
                                         INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS radiant RUNTIME DESTINATION bin)
if(TARGET radiant-mpi)
  add_dependencies(radiant radiant-mpi)
endif()
