#include "mitsuba_plugins.h"

#include <cstring>

namespace radiant {

namespace {

struct Named {
    const char *tag, *names;
};

// Mitsuba 3.6.4's plugin folder (mitsuba/plugins/*.so) and its Python integrators, by the XML
// tag that creates them, with 3.9.1's rawconstant; docs/scene-format.md lists them with what
// radiant supports.
const Named Plugins[] = {
    {"integrator", " aov depth direct moment path ptracer stokes volpath volpathmis prb "
                   "prb_basic prbvolpath direct_projective prb_projective "},
    {"bsdf", " blendbsdf bumpmap circular conductor dielectric diffuse hair mask measured "
             "measured_polarized normalmap null plastic polarizer pplastic principled "
             "principledthin retarder roughconductor roughdielectric roughplastic "
             "thindielectric twosided "},
    {"shape", " blender bsplinecurve cube cylinder disk instance linearcurve merge obj ply "
              "rectangle sdfgrid serialized shapegroup sphere "},
    {"emitter", " area constant directional directionalarea envmap point projector spot "},
    {"sensor", " batch distant irradiancemeter orthographic perspective radiancemeter "
               "thinlens "},
    {"film", " hdrfilm specfilm "},
    {"rfilter", " box catmullrom gaussian lanczos mitchell tent "},
    {"sampler", " independent ldsampler multijitter orthogonal stratified "},
    {"texture", " bitmap checkerboard mesh_attribute rawconstant volume "},
    {"spectrum", " blackbody d65 irregular regular srgb uniform "},
    {"medium", " heterogeneous homogeneous "},
    {"phase", " blendphase hg isotropic rayleigh sggx tabphase "},
    {"volume", " constvolume gridvolume "},
};

} // namespace

const char *mitsuba_plugin_tag(const std::string &name) {
    std::string word = " " + name + " ";
    for (const Named &n : Plugins)
        if (std::strstr(n.names, word.c_str())) return n.tag;
    return nullptr;
}

} // namespace radiant
