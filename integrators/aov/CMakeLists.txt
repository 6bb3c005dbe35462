radiant_add_plugin(aov SOURCES aov.cpp)
