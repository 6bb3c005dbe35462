radiant_add_plugin(bitmap SOURCES bitmap.cpp)
radiant_add_plugin(checkerboard SOURCES checkerboard.cpp)
radiant_add_plugin(mesh_attribute SOURCES mesh_attribute.cpp)
radiant_add_plugin(rawconstant SOURCES rawconstant.cpp)
