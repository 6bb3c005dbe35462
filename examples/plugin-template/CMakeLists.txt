# An out-of-tree radiant plugin project: one BSDF and one integrator, built against an
# installed radiant (cmake -DCMAKE_PREFIX_PATH=<radiant prefix>).
cmake_minimum_required(VERSION 3.22)
project(radiant-plugin-template LANGUAGES CXX)

find_package(radiant 0.1 REQUIRED)

# Each call builds plugins/NAME.so; `radiant render --plugin-path build/plugins` finds them.
radiant_add_plugin(example_diffuse SOURCES src/example_diffuse.cpp)
radiant_add_plugin(example_direct SOURCES src/example_direct.cpp)
