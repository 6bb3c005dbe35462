radiant_add_plugin(box SOURCES box.cpp)
radiant_add_plugin(tent SOURCES tent.cpp)
radiant_add_plugin(gaussian SOURCES gaussian.cpp)
