radiant_add_plugin(bitmap SOURCES bitmap.cpp)
