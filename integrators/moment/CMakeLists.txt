radiant_add_plugin(moment SOURCES moment.cpp)
