add_executable(radiant main.cpp commands.cpp progress.cpp)
target_link_libraries(radiant PRIVATE radiant::core CLI11::CLI11)
set_target_properties(radiant PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib"
                                         INSTALL_RPATH "$ORIGIN/../lib")
