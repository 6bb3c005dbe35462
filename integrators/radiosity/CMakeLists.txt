radiant_add_plugin(radiosity SOURCES radiosity.cpp mesher.cpp formfactor.cpp progressive.cpp
  hierarchical.cpp stochastic.cpp solution_io.cpp LIBS TBB::tbb)
