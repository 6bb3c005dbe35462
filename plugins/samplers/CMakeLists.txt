radiant_add_plugin(independent SOURCES independent.cpp)
