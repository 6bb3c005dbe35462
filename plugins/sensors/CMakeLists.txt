radiant_add_plugin(perspective SOURCES perspective.cpp)
