add_subdirectory(path)
add_subdirectory(moment)
add_subdirectory(whitted)
add_subdirectory(radiosity)
