# Pieces that several BSDFs share: Fresnel terms, IOR tables, microfacet distributions, roughness
# parameters, rough dielectric albedos, perturbed shading frames (bump and normal maps), the Phong family and Mitsuba
# 0.6's energy-conservation check.
add_library(radiant-materials STATIC common/fresnel.cpp common/ior.cpp common/microfacet.cpp
  common/roughness.cpp common/rough_albedo.cpp common/perturbed_frame.cpp common/energy.cpp common/phong_base.cpp)
target_link_libraries(radiant-materials PUBLIC radiant::core)
target_include_directories(radiant-materials PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

radiant_add_plugin(diffuse SOURCES diffuse.cpp)
radiant_add_plugin(null SOURCES null.cpp)
radiant_add_plugin(conductor SOURCES conductor.cpp LIBS radiant-materials)
radiant_add_plugin(dielectric SOURCES dielectric.cpp LIBS radiant-materials)
radiant_add_plugin(roughconductor SOURCES roughconductor.cpp LIBS radiant-materials)
radiant_add_plugin(principled SOURCES principled.cpp LIBS radiant-materials)
radiant_add_plugin(principledthin SOURCES principledthin.cpp LIBS radiant-materials)
radiant_add_plugin(roughdielectric SOURCES roughdielectric.cpp LIBS radiant-materials)
radiant_add_plugin(thindielectric SOURCES thindielectric.cpp LIBS radiant-materials)
radiant_add_plugin(twosided SOURCES twosided.cpp)
radiant_add_plugin(mask SOURCES mask.cpp)
radiant_add_plugin(blendbsdf SOURCES blendbsdf.cpp)
radiant_add_plugin(bumpmap SOURCES bumpmap.cpp LIBS radiant-materials)
radiant_add_plugin(normalmap SOURCES normalmap.cpp LIBS radiant-materials)
radiant_add_plugin(plastic SOURCES plastic.cpp LIBS radiant-materials)
radiant_add_plugin(roughplastic SOURCES roughplastic.cpp LIBS radiant-materials TBB::tbb)
radiant_add_plugin(phong SOURCES phong.cpp LIBS radiant-materials)
radiant_add_plugin(blinnphong SOURCES blinnphong.cpp LIBS radiant-materials)
radiant_add_plugin(roughdiffuse SOURCES roughdiffuse.cpp LIBS radiant-materials)
radiant_add_plugin(subsurface SOURCES subsurface.cpp subsurface_dipole.cpp subsurface_boundary.cpp
  LIBS radiant-materials TBB::tbb)
