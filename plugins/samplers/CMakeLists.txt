radiant_add_plugin(independent SOURCES independent.cpp)
    radiant_add_plugin(stratified SOURCES stratified.cpp)
        radiant_add_plugin(multijitter SOURCES multijitter.cpp)
            radiant_add_plugin(ldsampler SOURCES ldsampler.cpp)
