#include "ior.h"

#include "radiant/texture.h"

#include <array>
#include <utility>

namespace radiant {

namespace {

// Mitsuba 3's dielectric table.
const std::array<std::pair<const char *, float>, 23> Dielectrics = {{
    {"vacuum", 1.f},       {"helium", 1.000036f},        {"hydrogen", 1.000132f},
    {"air", 1.000277f},    {"carbon dioxide", 1.00045f}, {"water", 1.333f},
    {"acetone", 1.36f},    {"ethanol", 1.361f},          {"carbon tetrachloride", 1.461f},
    {"glycerol", 1.4729f}, {"benzene", 1.501f},          {"silicone oil", 1.52045f},
    {"bromine", 1.661f},   {"water ice", 1.31f},         {"fused quartz", 1.458f},
    {"pyrex", 1.47f},      {"acrylic glass", 1.49f},     {"polypropylene", 1.49f},
    {"bk7", 1.5046f},      {"sodium chloride", 1.544f},  {"amber", 1.55f},
    {"pet", 1.575f},       {"diamond", 2.419f},
}};

struct Metal {
    const char *name;
    Color eta, k;
};

// RGB (eta, k) that Mitsuba 3.6.4's scalar_rgb variant derives from its measured spectra
// (read back from its `conductor` plugin). CsI, d-C, SnTe and ThF4 fail to load in that
// Mitsuba and are left out.
const Metal Metals[] = {
    {"none", {0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}},
    {"a-C", {2.94405f, 2.22714f, 1.96816f}, {0.887465f, 0.799299f, 0.81529f}},
    {"Ag", {0.155276f, 0.116728f, 0.138388f}, {4.82835f, 3.12222f, 2.1469f}},
    {"Al", {1.6575f, 0.880405f, 0.521244f}, {9.22381f, 6.2695f, 4.837f}},
    {"AlAs", {3.6053f, 3.23294f, 2.21632f}, {0.000679437f, 0.f, 0.00751271f}},
    {"AlSb", {0.f, 4.13937f, 4.66925f}, {0.f, 0.0940091f, 1.30057f}},
    {"Au", {0.143036f, 0.375307f, 1.44205f}, {3.983f, 2.38556f, 1.60336f}},
    {"Be", {4.18501f, 3.18503f, 2.78406f}, {3.83547f, 3.01012f, 2.86899f}},
    {"Cr", {4.36967f, 2.91651f, 1.6549f}, {5.20655f, 4.23131f, 3.7547f}},
    {"Cu", {0.201005f, 0.92375f, 1.10222f}, {3.91326f, 2.45305f, 2.14209f}},
    {"Cu2O", {3.55177f, 2.94987f, 2.75188f}, {0.114207f, 0.193897f, 0.606134f}},
    {"CuO", {3.24754f, 2.44781f, 2.21022f}, {0.52109f, 0.570031f, 0.722179f}},
    {"Hg", {2.39894f, 1.44003f, 0.90957f}, {6.32759f, 4.37192f, 3.42176f}},
    {"HgTe", {4.77904f, 3.2312f, 2.6599f}, {1.63161f, 1.58081f, 1.72929f}},
    {"Ir", {3.0863f, 2.08219f, 1.61791f}, {5.59215f, 4.06709f, 3.26731f}},
    {"K", {0.0640432f, 0.0464098f, 0.0381849f}, {2.1042f, 1.34894f, 0.913126f}},
    {"Li", {0.265791f, 0.195618f, 0.220949f}, {3.54015f, 2.31112f, 1.66861f}},
    {"MgO", {2.08958f, 1.65072f, 1.59488f}, {4.3327e-12f, 0.f, 2.49865e-11f}},
    {"Mo", {4.48397f, 3.52513f, 2.77631f}, {4.11144f, 3.42083f, 3.15061f}},
    {"Na_palik", {0.0602694f, 0.0561409f, 0.0619884f}, {3.17927f, 2.11249f, 1.57904f}},
    {"Nb", {3.42007f, 2.79009f, 2.39563f}, {3.44139f, 2.73767f, 2.57975f}},
    {"Ni_palik", {2.3673f, 1.66337f, 1.46708f}, {4.49881f, 3.05015f, 2.34544f}},
    {"Rh", {2.58579f, 1.86022f, 1.55426f}, {6.78226f, 4.70299f, 3.97607f}},
    {"Se", {4.05831f, 2.84294f, 2.82085f}, {0.75405f, 0.638444f, 0.521808f}},
    {"SiC", {3.17234f, 2.52597f, 2.47937f}, {7.53766e-07f, 0.f, 1.01925e-05f}},
    {"Ta", {2.06272f, 2.39294f, 2.62793f}, {2.40836f, 1.74149f, 1.94703f}},
    {"Te", {7.39023f, 4.4821f, 2.63711f}, {3.25602f, 3.52706f, 3.29205f}},
    {"TiC", {3.70053f, 2.83742f, 2.58229f}, {3.26564f, 2.35159f, 2.17279f}},
    {"TiN", {1.64845f, 1.15052f, 1.37982f}, {3.36833f, 1.9435f, 1.10207f}},
    {"TiO2", {3.45661f, 2.80174f, 2.90517f}, {0.000105265f, 0.f, 0.000652887f}},
    {"VC", {3.65757f, 2.75274f, 2.53267f}, {3.0683f, 2.19869f, 1.96319f}},
    {"V_palik", {4.27758f, 3.51295f, 2.76107f}, {3.4913f, 2.88945f, 3.11152f}},
    {"VN", {2.8656f, 2.11919f, 1.94009f}, {3.03224f, 2.05612f, 1.61631f}},
    {"W", {4.37082f, 3.30025f, 2.99841f}, {3.50064f, 2.60487f, 2.27323f}},
};

} // namespace

float read_ior(const Properties &props, const std::string &name, const std::string &def) {
    auto type = props.type_of(name);
    if (type == PropertyType::Float || type == PropertyType::Integer) {
        float ior = props.get_float(name);
        if (!(ior > 0)) throw props.error(name, fmt::format("{} must be positive", name));
        return ior;
    }
    std::string value = props.get_string(name, def);
    for (auto &[n, ior] : Dielectrics)
        if (value == n) return ior;
    std::string names;
    for (auto &[n, ior] : Dielectrics) names += (names.empty() ? "" : ", ") + std::string(n);
    throw props.error(name, fmt::format("unknown index of refraction '{}' (a number or one of: {})",
                                        value, names));
}

void read_conductor_ior(const Properties &props, std::shared_ptr<Texture> &eta,
                        std::shared_ptr<Texture> &k) {
    if (props.has("eta") || props.has("k")) {
        if (props.has("material"))
            throw props.error("material", "give either material or eta and k, not both");
        eta = props.get_texture("eta", Color(0.f));
        k = props.get_texture("k", Color(1.f));
        return;
    }
    std::string material = props.get_string("material", "none");
    for (const Metal &m : Metals)
        if (material == m.name) {
            eta = std::make_shared<ConstantTexture>(m.eta);
            k = std::make_shared<ConstantTexture>(m.k);
            return;
        }
    std::string names;
    for (const Metal &m : Metals) names += (names.empty() ? "" : ", ") + std::string(m.name);
    throw props.error("material",
                      fmt::format("unknown conductor '{}' (one of: {})", material, names));
}

} // namespace radiant
